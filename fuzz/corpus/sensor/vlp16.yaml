# Velodyne VLP-16: 16 channels from -15 to +15 degrees every 2 degrees, 0.2 degree columns at
# 10 Hz, up to 100 m, about 3 cm range accuracy.
name: vlp16
channels:
  elevation_deg: [-15, -13, -11, -9, -7, -5, -3, -1, 1, 3, 5, 7, 9, 11, 13, 15]
horizontal_resolution_deg: 0.2
rotation_hz: 10
min_range: 0.3
max_range: 100
range_noise: 0.03
mount: {link: lidar_link}
seed: 1
