from glob import glob

from setuptools import find_packages, setup

package_name = 'sd2_learning'

setup(
    name=package_name,
    version='0.1.0',
    packages=find_packages(exclude=['test']),
    data_files=[
        ('share/ament_index/resource_index/packages', ['resource/' + package_name]),
        ('share/' + package_name, ['package.xml']),
        ('share/' + package_name + '/config', glob('config/*.yaml')),
    ],
    install_requires=['setuptools'],
    zip_safe=False,
    extras_require={'test': ['pytest']},
    maintainer='sd2 developers',
    maintainer_email='dev@example.com',
    description=('The adaptive unit of Salatian, Yi and Zheng (1997): neural '
                 'reinforcement learning of slope gaits from toe-heel force differences.'),
    license='Apache-2.0',
    entry_points={
        'console_scripts': [
            'adaptive_unit = sd2_learning.adaptive_unit_node:main',
        ],
    },
)
