# The paper's generic layout: 360 degree round scanning with elevations in [-15, 15] degrees
# (Sec. III); here 31 channels every degree, 0.2 degree columns at 10 Hz, up to 100 m.
name: paper
channels:
  elevation_deg: [-15, -14, -13, -12, -11, -10, -9, -8, -7, -6, -5, -4, -3, -2, -1, 0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15]
horizontal_resolution_deg: 0.2
rotation_hz: 10
min_range: 0.3
max_range: 100
range_noise: 0.02
mount: {link: lidar_link}
seed: 1
