motion: [1, 2]
