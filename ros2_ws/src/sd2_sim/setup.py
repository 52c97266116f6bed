from glob import glob

from setuptools import find_packages, setup

package_name = 'sd2_sim'

setup(
    name=package_name,
    version='0.1.0',
    packages=find_packages(exclude=['test']),
    package_data={package_name: ['model/*.xml', 'model/*.md', 'model/*.png']},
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
    description=('MuJoCo model of the SD-2 knee-less biped (9 links, 8 joints, toe/heel '
                 'strain gauges) and the simulator node.'),
    license='Apache-2.0',
    entry_points={
        'console_scripts': [
            'sim_node = sd2_sim.sim_node:main',
        ],
    },
)
