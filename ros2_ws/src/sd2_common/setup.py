from setuptools import find_packages, setup

package_name = 'sd2_common'

setup(
    name=package_name,
    version='0.1.0',
    packages=find_packages(exclude=['test']),
    package_data={package_name: ['fastdds_localhost.xml']},
    data_files=[
        ('share/ament_index/resource_index/packages', ['resource/' + package_name]),
        ('share/' + package_name, ['package.xml']),
    ],
    install_requires=['setuptools'],
    zip_safe=False,
    extras_require={'test': ['pytest']},
    maintainer='sd2 developers',
    maintainer_email='dev@example.com',
    description='What every SD-2 node shares: joint order, parameters, files, topic names, tick pairing, rclpy glue.',
    license='Apache-2.0',
)
