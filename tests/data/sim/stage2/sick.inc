define sicklaser laser
(
  range_min 0.0
  # distance range
  range_max 8.0
  # angular field of view
  fov 180.0
  # number of samples
  samples 361
  size [0.14 0.14]
  color "blue"
  laser_return 1
)
