io:
  format: auto
  shift_threshold: 5000
dataset:
  frames: "0:4:2"
  sweep_period: 0.1
