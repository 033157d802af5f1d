# Bebal Studio: devices to mount on bebal_pioneer (Stage 4 syntax).

# A SICK-LMS-like laser: 180 degrees, 181 samples, 0-8 m.
define bebal_sick ranger
(
  sensor( range [ 0.0 8.0 ] fov 180 samples 181 )
  size [ 0.156 0.155 0.19 ]
  color "blue"
)

# A colour camera: 60 degrees, 80 x 60 pixels, 0-8 m.
define bebal_camera blobfinder
(
  range 8.0
  fov 60
  image [ 80 60 ]
  size [ 0.05 0.05 0.05 ]
)

# A two-paddle gripper: size x = reach in front of its pose, y = opening between the paddles.
define bebal_gripper gripper
(
  size [ 0.20 0.30 0.10 ]
  color "red"
)

# A graspable block.
define bebal_block model
(
  size [ 0.20 0.20 0.20 ]
  color "green"
  gripper_return 1
)
