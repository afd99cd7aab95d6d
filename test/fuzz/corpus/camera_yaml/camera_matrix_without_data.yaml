width: 640
height: 480
camera_matrix: {rows: 3, cols: 3}
