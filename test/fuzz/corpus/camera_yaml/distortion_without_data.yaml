width: 640
height: 480
K: [525, 0, 320, 0, 525, 240, 0, 0, 1]
distortion_coefficients: {rows: 1, cols: 5}
