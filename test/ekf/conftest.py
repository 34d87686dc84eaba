"""Make the stand-in models importable and keep plots headless."""
import os

os.environ.setdefault('MPLBACKEND', 'Agg')
# test/ekf is on the pytest pythonpath (pytest.ini), so standin_models imports by name.
