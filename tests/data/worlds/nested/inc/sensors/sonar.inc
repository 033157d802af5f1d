define ring ranger ( sensor( pose [ 0.2 0 0 0 ] range [ 0 5 ] fov 15 samples 1 ) )
