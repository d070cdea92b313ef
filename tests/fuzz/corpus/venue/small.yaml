format: trot-venue
version: 1
name: t
light: {level: 0.5, match_range: [0.5, 0.9]}
camera: {blur: false}
materials: {robot_body: [1, 2, 3]}
