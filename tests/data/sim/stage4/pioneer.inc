# Desc: Device definitions for a Pioneer-2DX-like robot (Stage 4.x syntax).
# Written for Bebal Studio's tests in the style of Stage 4.3's pioneer.inc. As in Stage 4.3,
# pioneer_base has no body block: pioneer2dx's octagon is the whole body.

# one sonar transducer
define pioneer_sonar sensor
(
  # size of each transducer [xsize ysize zsize] in metres
  size [ 0.01 0.05 0.01 ]
  # range bounds [min max]
  range [ 0 5.0 ]
  # angular field of view in degrees
  fov 15
  # number of samples spread over the fov
  samples 1
  # colour that ranges are drawn in the GUI
  color_rgba [ 0 1 0 0.2 ]
)

# the 16-transducer ring, poses [x y z heading]
define p2dx_sonar ranger
(
  pioneer_sonar( pose [ 0.075 0.130 0 90 ] )
  pioneer_sonar( pose [ 0.115 0.115 0 50 ] )
  pioneer_sonar( pose [ 0.150 0.080 0 30 ] )
  pioneer_sonar( pose [ 0.170 0.025 0 10 ] )
  pioneer_sonar( pose [ 0.170 -0.025 0 -10 ] )
  pioneer_sonar( pose [ 0.150 -0.080 0 -30 ] )
  pioneer_sonar( pose [ 0.115 -0.115 0 -50 ] )
  pioneer_sonar( pose [ 0.075 -0.130 0 -90 ] )
  pioneer_sonar( pose [ -0.155 -0.130 0 -90 ] )
  pioneer_sonar( pose [ -0.195 -0.115 0 -130 ] )
  pioneer_sonar( pose [ -0.230 -0.080 0 -150 ] )
  pioneer_sonar( pose [ -0.250 -0.025 0 -170 ] )
  pioneer_sonar( pose [ -0.250 0.025 0 170 ] )
  pioneer_sonar( pose [ -0.230 0.080 0 150 ] )
  pioneer_sonar( pose [ -0.195 0.115 0 130 ] )
  pioneer_sonar( pose [ -0.155 0.130 0 90 ] )
)

define pioneer_base position
(
  color "red"            # default colour
  drive "diff"           # differential steering model
  gui_nose 1             # draw a nose so we can see which way it points
  obstacle_return 1      # can hit things
  ranger_return 0.5      # reflects sonar beams
  blob_return 1          # seen by blobfinders
  fiducial_return 1      # seen as "1" by fiducial finders

  localization "gps"
  localization_origin [ 0 0 0 0 ]

  # four DOF kinematics limits [ xmin xmax ymin ymax zmin zmax amin amax ]
  velocity_bounds [ -0.5 0.5 0 0 0 0 -90.0 90.0 ]
  acceleration_bounds [ -0.5 0.5 0 0 0 0 -90 90.0 ]

)

define pioneer2dx_base_no_sonar pioneer_base
(
  # actual size [x y z] in metres
  size [ 0.44 0.38 0.22 ]
  # the centre of rotation is offset from the centre of area
  origin [ -0.04 0 0 0 ]
  # estimated mass in kg
  mass 23.0
)

define pioneer2dx_base pioneer2dx_base_no_sonar
(
  # the sonar ring, slightly below the top of the robot
  p2dx_sonar( pose [ 0 0 -0.03 0 ] )
)

define pioneer2dx pioneer2dx_base
(
  # nicer body shape: an octagon
  block
  (
    points 8
    point[0] [ -0.2 0.12 ]
    point[1] [ -0.2 -0.12 ]
    point[2] [ -0.12 -0.2555 ]
    point[3] [ 0.12 -0.2555 ]
    point[4] [ 0.2 -0.12 ]
    point[5] [ 0.2 0.12 ]
    point[6] [ 0.12 0.2555 ]
    point[7] [ -0.12 0.2555 ]
    z [ 0 0.22 ]
  )
)
