"""ament_python package tplatform_hw_sim.

Installs its part of the repository's ``config/``: ``config/hw_sim`` (the amplifier_sim
node's parameter file) into its share folder. The plant's platform file is tplatform_core's.
"""
import os
from pathlib import Path

from setuptools import find_packages, setup

PACKAGE = 'tplatform_hw_sim'
HERE = Path(__file__).resolve().parent
CONFIG = HERE.parent.parent / 'config'


def config_data_files(folder: str):
    """(install folder, [files]) pairs for the YAML files of config/<folder>."""
    pairs = {}
    for path in sorted((CONFIG / folder).rglob('*.yaml')):
        dest = str(Path('share') / PACKAGE / 'config' / path.relative_to(CONFIG).parent)
        pairs.setdefault(dest, []).append(os.path.relpath(path, HERE))
    return sorted(pairs.items())


setup(
    name=PACKAGE,
    version='0.1.0',
    packages=find_packages(exclude=['test']),
    data_files=[
        ('share/ament_index/resource_index/packages', ['resource/' + PACKAGE]),
        ('share/' + PACKAGE, ['package.xml']),
        *config_data_files('hw_sim'),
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
