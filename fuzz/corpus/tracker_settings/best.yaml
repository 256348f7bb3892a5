# autoscan tune seed
tracker: stanley
params:
  stanley.gain: 1.1809494938926945
  stanley.heading-gain: 4.680391391950251
