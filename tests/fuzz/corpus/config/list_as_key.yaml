motion: 2]
[1, 2]