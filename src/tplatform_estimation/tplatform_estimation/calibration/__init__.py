"""Calibration pipeline (paper Section V-B); see pipeline.py."""
