# A second venue for the vision, unlike the simulator's own (which the shipped colour table is
# learnt on): a warmer, dimmer hall light that changes during a match, a yellower carpet, a
# brown-grey hall, a redder ball, grey robot bodies under crimson and navy uniforms, and a
# noisier camera. Nothing in the vision is tuned on it; `trot venue render` draws its images.
format: trot-venue
version: 1
name: hall_b
light:
  level: 0.85
  colour: [1.0, 0.93, 0.8]
  variation: 0.25
  match_range: [0.75, 1.0]
camera:
  noise_y: 6
  noise_uv: 3
  blur: true
materials:
  hall: [120, 110, 100]
  white: [225, 228, 220]
  green: [70, 150, 40]
  dark_blue: [30, 35, 120]
  light_blue: [60, 160, 215]
  orange: [245, 95, 25]
  yellow: [235, 200, 30]
  red: [190, 20, 55]
  pink: [230, 90, 160]
  robot_body: [105, 108, 112]
