"""ament_python package tplatform_hw_sim."""
from setuptools import find_packages, setup

PACKAGE = 'tplatform_hw_sim'

setup(
    name=PACKAGE,
    version='0.1.0',
    packages=find_packages(exclude=['test']),
    data_files=[
        ('share/ament_index/resource_index/packages', ['resource/' + PACKAGE]),
        ('share/' + PACKAGE, ['package.xml']),
    ],
    install_requires=['setuptools'],
    zip_safe=True,
    maintainer='T-Platform maintainers',
    maintainer_email='maintainers@tplatform.example.org',
    description='Simulated HV amplifier driver with the T-Platform plant behind it.',
    license='Apache-2.0',
    entry_points={
        'console_scripts': [
            'amplifier_sim = tplatform_hw_sim.nodes.amplifier_sim:main',
            'simulate = tplatform_hw_sim.cli.simulate:main',
            'warm_kernels = tplatform_hw_sim.cli.warm_kernels:main',
        ],
    },
)
