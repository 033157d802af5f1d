# Bebal Studio: a floorplan (bitmap walls) and a zone (Stage 4 syntax).

define bebal_floorplan model
(
  color "gray30"
  boundary 0
  obstacle_return 1
)

# A named marked area: no collisions, transparent to sonar and laser, seen by cameras.
define zone model
(
  color "yellow"
  size [ 2 2 0.01 ]
  obstacle_return 0
  ranger_return -1
)
