from setuptools import find_packages, setup

package_name = 'sd2_bag'

setup(
    name=package_name,
    version='0.1.0',
    packages=find_packages(exclude=['test']),
    data_files=[
        ('share/ament_index/resource_index/packages', ['resource/' + package_name]),
        ('share/' + package_name, ['package.xml']),
    ],
    install_requires=['setuptools'],
    zip_safe=False,
    extras_require={'test': ['pytest']},
    maintainer='sd2 developers',
    maintainer_email='dev@example.com',
    description='rosbag2-layout MCAP writer with recovery, recorder node, replay and run analysis for the SD-2 graph.',
    license='Apache-2.0',
    entry_points={
        'console_scripts': [
            'recorder = sd2_bag.recorder_node:main',
            'replay = sd2_bag.replay:main',
        ],
    },
)
