"""Offline evaluation: errors of pose estimates against the camera (no rclpy)."""
