from setuptools import find_packages, setup

package_name = 'sd2_bringup'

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
    maintainer='sd2 developers',
    maintainer_email='dev@example.com',
    description='Stack launcher, scenarios, batch runner, run monitor and gait design for the SD-2 graph.',
    license='Apache-2.0',
    entry_points={
        'console_scripts': [
            'stack_container = sd2_bringup.container:main',
        ],
    },
)
