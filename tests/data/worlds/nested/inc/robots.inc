include "../common/colors.inc"   # up one folder, relative to this file
include "sensors/sonar.inc"      # down one folder

define robot position ( color_of_team() size [ 0.4 0.4 0.2 ] ring() )
