include "./common.inc"
define thing_b thing ( color "blue" )
