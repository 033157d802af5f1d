define thing model ( )
include "sub/c.inc"
