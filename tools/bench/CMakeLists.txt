# Benchmarks: each prints its figures and ratios; none of them is a test.
add_subdirectory(raycast)
