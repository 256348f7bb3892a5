# Hesai Pandar40P: the beam table as published in Hesai's drivers (channel 1 to 40), 0.2 degree
# columns at 10 Hz (1800 columns, 720,000 points/s), 0.3-200 m, about 2 cm range accuracy.
name: pandar40p
channels:
  elevation_deg: [15, 11, 8, 5, 3, 2, 1.67, 1.33, 1, 0.67, 0.33, 0, -0.33, -0.67, -1, -1.33, -1.66, -2, -2.33, -2.67, -3, -3.33, -3.67, -4, -4.33, -4.67, -5, -5.33, -5.67, -6, -7, -8, -9, -10, -11, -12, -13, -14, -19, -25]
  azimuth_offset_deg: [-1.042, -1.042, -1.042, -1.042, -1.042, -1.042, 3.125, -5.208, -1.042, 3.125, -5.208, -1.042, 3.125, -5.208, -1.042, 3.125, -5.208, -1.042, 3.125, -5.208, -1.042, 3.125, -5.208, -1.042, 3.125, -5.208, -1.042, 3.125, -5.208, -1.042, -1.042, -1.042, -1.042, -1.042, -1.042, -1.042, -1.042, -1.042, -1.042, -1.042]
horizontal_resolution_deg: 0.2
rotation_hz: 10
min_range: 0.3
max_range: 200
range_noise: 0.02
dropout: {probability: 0.0, at_max_range: 0.0}
mount: {link: lidar_link}
seed: 1
