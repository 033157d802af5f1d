# A SICK LMS200-like scanner in Player/Stage 2.x syntax (Bebal Studio test data).
define sick_laser laser
(
  range_min 0.0
  range_max 8.0
  fov 180.0
  samples 361
  color "blue"
  size [ 0.14 0.14 ]
)
