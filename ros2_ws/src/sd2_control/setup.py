from glob import glob

from setuptools import find_packages, setup

package_name = 'sd2_control'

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
    description='SD-2 static gait (8 primitive points), gait memory, PI joint control and COG projection.',
    license='Apache-2.0',
    entry_points={
        'console_scripts': [
            'pi_controller = sd2_control.pi_controller_node:main',
            'gait_memory = sd2_control.gait_memory_node:main',
        ],
    },
)
