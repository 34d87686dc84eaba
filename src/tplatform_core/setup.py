"""ament_python package tplatform_core: the modules tplatform_hw_sim and tplatform_estimation share.

It installs the platform parameter files (the repository's ``config/platform``) into its
share folder: the model's files belong to the package that holds the model.
"""
import os
from pathlib import Path

from setuptools import find_packages, setup

PACKAGE = 'tplatform_core'
HERE = Path(__file__).resolve().parent
CONFIG = HERE.parent.parent / 'config'


def config_data_files(*folders: str):
    """(install folder, [files]) pairs for the YAML files of the given config/ subfolders."""
    pairs = {}
    for folder in folders:
        for path in sorted((CONFIG / folder).rglob('*.yaml')):
            rel = path.relative_to(CONFIG).parent
            dest = str(Path('share') / PACKAGE / 'config' / rel)
            # colcon wants data_files relative to the package folder.
            pairs.setdefault(dest, []).append(os.path.relpath(path, HERE))
    return sorted(pairs.items())


setup(
    name=PACKAGE,
    version='0.1.0',
    packages=find_packages(exclude=['test']),
    data_files=[
        ('share/ament_index/resource_index/packages', ['resource/' + PACKAGE]),
        ('share/' + PACKAGE, ['package.xml']),
        *config_data_files('platform'),
    ],
    install_requires=['setuptools'],
    zip_safe=True,
    maintainer='T-Platform maintainers',
    maintainer_email='maintainers@tplatform.example.org',
    description='Shared core of the T-Platform packages: parameters, topics, model, bag I/O, '
                'node adapters.',
    license='Apache-2.0',
)
