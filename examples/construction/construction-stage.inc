# Bebal Studio: a Pioneer 2DX as Stage 2.1 models it, for the Stage-faithful construction worlds
# (construction-stage-N.world). Written for Bebal Studio in Stage 4 syntax; the values are
# Stage's own, each with the Stage file and version it comes from (github.com/rtv/Stage).
include "bebal/devices.inc"

# One sonar transducer. Stage 2.1.0 worlds/pioneer.inc (p2dx_sonar): sview [0 5.0 15] (0-5 m,
# 15 degree field of view), ssize [0.01 0.05]. Stage 2.1.0 src/model_ranger.c casts
# ray_count = 3 rays (its default, sraycount) over the fov and reads the nearest: the world
# key bebal_sonar_rays 3 does that here. Stage 2.x adds no range noise (ranger_noise_test is
# commented out); Stage 4.3 has `noise [range_const range_prop angular]` (libstage/
# model_ranger.cc), and its worlds/sensor_noise_demo.world uses noise [0.01 0.00 0.5], where
# range_const is a variance: Gaussian noise of sd 0.1 m. Here `noise` is the sd: 0.1.
define stage_sonar sensor
(
  range [ 0.0 5.0 ]
  fov 15
  samples 1
  noise 0.1
)

# The ring: Stage 2.1.0 worlds/pioneer.inc, p2dx_sonar spose[0..15] [x y heading].
define stage_p2dx_sonar ranger
(
  stage_sonar( pose [  0.075  0.130 0   90 ] )
  stage_sonar( pose [  0.115  0.115 0   50 ] )
  stage_sonar( pose [  0.150  0.080 0   30 ] )
  stage_sonar( pose [  0.170  0.025 0   10 ] )
  stage_sonar( pose [  0.170 -0.025 0  -10 ] )
  stage_sonar( pose [  0.150 -0.080 0  -30 ] )
  stage_sonar( pose [  0.115 -0.115 0  -50 ] )
  stage_sonar( pose [  0.075 -0.130 0  -90 ] )
  stage_sonar( pose [ -0.155 -0.130 0  -90 ] )
  stage_sonar( pose [ -0.195 -0.115 0 -130 ] )
  stage_sonar( pose [ -0.230 -0.080 0 -150 ] )
  stage_sonar( pose [ -0.250 -0.025 0 -170 ] )
  stage_sonar( pose [ -0.250  0.025 0  170 ] )
  stage_sonar( pose [ -0.230  0.080 0  150 ] )
  stage_sonar( pose [ -0.195  0.115 0  130 ] )
  stage_sonar( pose [ -0.155  0.130 0   90 ] )
)

# The SICK LMS200: Stage 2.1.0 worlds/sick.inc (sick_laser): range_min 0, range_max 8,
# fov 180, samples 361, size [0.14 0.14]. Noise as the sonar's (Stage 4.3 sensor_noise_demo).
define stage_sick ranger
(
  sensor( range [ 0.0 8.0 ] fov 180 samples 361 noise 0.1 )
  size [ 0.14 0.14 0.19 ]
  color "blue"
)

# The blobfinder: Stage 2.1.0 src/model_blobfinder.c, STG_DEFAULT_BLOB_SCANWIDTH 80,
# STG_DEFAULT_BLOB_SCANHEIGHT 60, STG_DEFAULT_BLOB_RANGEMAX 8.0; its field of view is the zoom
# of the ptz it sits on, src/model_ptz.c STG_DEFAULT_PTZ_ZOOM = DTOR(60). The world key
# bebal_blobfinder "stage" computes its image as Stage 2.1's blobfinder_update does.
define stage_camera blobfinder
(
  range 8.0
  fov 60
  image [ 80 60 ]
  size [ 0.05 0.05 0.05 ]
)

# The robot. Stage 2.1.0 worlds/pioneer.inc (pioneer2dx): size [0.44 0.33], the 8-point
# outline below, drive "diff". Not taken over: its origin [-0.04 0 0] (the centre of rotation
# 4 cm behind the centre of area; here the robot turns about its centre, as in the default
# worlds, so the gripper and camera poses stay those of construction-N.world).
# Stage 2.x's position model limits only position control, not velocity commands; the Pioneer's
# limits are from Stage 4.3 worlds/pioneer.inc (pioneer_base): velocity_bounds
# [-0.5 0.5 0 0 0 0 -90.0 90.0 ] (0.5 m/s, 90 deg/s) and acceleration_bounds
# [-0.5 0.5 0 0 0 0 -90 90.0 ] (0.5 m/s², 90 deg/s²).
define stage_pioneer position
(
  size [ 0.44 0.33 0.22 ]
  block(
    points 8
    point[0] [  0.23  0.05 ]
    point[1] [  0.15  0.15 ]
    point[2] [ -0.15  0.15 ]
    point[3] [ -0.23  0.05 ]
    point[4] [ -0.23 -0.05 ]
    point[5] [ -0.15 -0.15 ]
    point[6] [  0.15 -0.15 ]
    point[7] [  0.23 -0.05 ]
  )
  color "blue"
  drive "diff"
  velocity_bounds [ -0.5 0.5 0 0 0 0 -90 90 ]
  acceleration_bounds [ -0.5 0.5 0 0 0 0 -90 90 ]
  stage_p2dx_sonar()
)
