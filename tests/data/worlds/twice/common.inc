define thing model ( size [ 1 1 1 ] )
