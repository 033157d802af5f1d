include "common.inc"
define thing_a thing ( color "red" )
