# Four-Legged League field, 2005-2006 rules (see data/fields/README.md for every key).
# Field frame: origin at the centre spot, x along the field towards the yellow goal, y to the
# left when looking along +x, z up. Millimetres.
format: trot-field
version: 1
name: Four-Legged League 2005-2006

field:
  length: 5400          # field of play, goal line to goal line
  width: 3600           # side line to side line
  line_width: 25
  center_circle_diameter: 360
  fringe_side: 200      # carpet beyond the side lines
  fringe_end: 300       # carpet beyond the goal lines

goal_box:
  width: 1300           # across the field (y)
  depth: 650            # into the field (x)

goals:
  - colour: light_blue  # sky-blue goal at the -x end
    x: -2700
    width: 800
    height: 300
    depth: 300
  - colour: yellow
    x: 2700
    width: 800
    height: 300
    depth: 300

beacon_geometry:
  radius: 50
  white_height: 200     # white base below the colour bands
  band_height: 100      # each of the two colour bands

# Each beacon: its place, and its colours from top to bottom above the white base.
beacons:
  - name: yellow_left
    x: 1350
    y: 1950
    top: pink
    bottom: yellow
  - name: yellow_right
    x: 1350
    y: -1950
    top: yellow
    bottom: pink
  - name: blue_left
    x: -1350
    y: 1950
    top: light_blue
    bottom: pink
  - name: blue_right
    x: -1350
    y: -1950
    top: pink
    bottom: light_blue

ball:
  diameter: 80          # the orange AIBO ball, 8 cm
  mass_g: 50
