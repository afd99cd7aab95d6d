# Pinhole intrinsics of the synthetic Primesense-like camera (no distortion).
image_width: 640
image_height: 480
fx: 525
fy: 525
cx: 319.5
cy: 239.5
? [a]
: 1
