# Robots of Bebal Studio's studio tests, in Stage 4.x syntax (our own models, not Stage's):
# a sonar-only, a laser-only and a sensorless differential-drive robot.

# one sonar transducer: a single beam
define bot_transducer sensor
(
  size [ 0.01 0.05 0.01 ]
  range [ 0 4.0 ]
  fov 20
  samples 1
)

# six transducers: front, front-left, front-right, left, right, back
define bot_ring ranger
(
  bot_transducer( pose [ 0.20 0.00 0 0 ] )
  bot_transducer( pose [ 0.17 0.10 0 40 ] )
  bot_transducer( pose [ 0.17 -0.10 0 -40 ] )
  bot_transducer( pose [ 0.00 0.20 0 90 ] )
  bot_transducer( pose [ 0.00 -0.20 0 -90 ] )
  bot_transducer( pose [ -0.20 0.00 0 180 ] )
)

# a 180-degree scanner with 90 samples
define bot_scanner ranger
(
  size [ 0.10 0.10 0.10 ]
  sensor( range [ 0 6.0 ] fov 180 samples 90 )
)

define bot position
(
  size [ 0.40 0.40 0.25 ]
  drive "diff"
  gui_nose 1
  obstacle_return 1
  ranger_return 1
  # [ xmin xmax ymin ymax zmin zmax amin amax ]
  velocity_bounds [ -0.4 0.4 0 0 0 0 -90 90 ]
)

define sonarbot bot ( color "orange" bot_ring() )
define laserbot bot ( color "purple" bot_scanner( pose [ 0.12 0 0 0 ] ) )
define plainbot bot ( color "gray50" )
