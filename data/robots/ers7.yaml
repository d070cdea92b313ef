# ERS-7 class robot model: the one source of truth for motion, vision and the simulator.
# Read and checked by trot::motion::loadRobotModel (motion/include/trot/motion/robot_model.hpp).
# Documented in data/robots/README.md. Units: mm, rad, g, rad/s.
# Frames: body frame origin at the body centre, x forward, y left, z up.
format: trot-robot
version: 1
name: ers7

body:
  length: 300        # outline used for collisions (DESIGN: about 30 x 18 cm)
  width: 180
  height: 100
  mass_g: 1100

# Each leg: shoulder position in the body frame, then three joints in chain order. A joint
# rotates about `axis` (a unit axis of the frame it sits in) and the next element starts at
# `offset` from it. The closed-form IK needs rotator about +-y, abductor about +-x, knee about
# +-y and segments straight along -z; the loader checks that.
legs:
  - name: LF
    shoulder: [65, 62.5, 0]
    joints:
      - { joint: lf_rotator,  axis: [0, -1, 0], min: -2.03, max: 2.23, speed: 7.0, offset: [0, 0, 0] }
      - { joint: lf_abductor, axis: [1, 0, 0],  min: -0.16, max: 1.53, speed: 7.0, offset: [0, 0, -69.5] }
      - { joint: lf_knee,     axis: [0, -1, 0], min: -0.44, max: 2.13, speed: 7.0, offset: [0, 0, -71.5] }
  - name: RF
    shoulder: [65, -62.5, 0]
    joints:
      - { joint: rf_rotator,  axis: [0, -1, 0], min: -2.03, max: 2.23, speed: 7.0, offset: [0, 0, 0] }
      - { joint: rf_abductor, axis: [-1, 0, 0], min: -0.16, max: 1.53, speed: 7.0, offset: [0, 0, -69.5] }
      - { joint: rf_knee,     axis: [0, -1, 0], min: -0.44, max: 2.13, speed: 7.0, offset: [0, 0, -71.5] }
  - name: LH
    shoulder: [-65, 62.5, 0]
    joints:
      - { joint: lh_rotator,  axis: [0, -1, 0], min: -2.23, max: 2.03, speed: 7.0, offset: [0, 0, 0] }
      - { joint: lh_abductor, axis: [1, 0, 0],  min: -0.16, max: 1.53, speed: 7.0, offset: [0, 0, -69.5] }
      - { joint: lh_knee,     axis: [0, 1, 0],  min: -0.44, max: 2.13, speed: 7.0, offset: [0, 0, -76.5] }
  - name: RH
    shoulder: [-65, -62.5, 0]
    joints:
      - { joint: rh_rotator,  axis: [0, -1, 0], min: -2.23, max: 2.03, speed: 7.0, offset: [0, 0, 0] }
      - { joint: rh_abductor, axis: [-1, 0, 0], min: -0.16, max: 1.53, speed: 7.0, offset: [0, 0, -69.5] }
      - { joint: rh_knee,     axis: [0, 1, 0],  min: -0.44, max: 2.13, speed: 7.0, offset: [0, 0, -76.5] }

# Head chain: tilt at the neck base, pan and nod at the top of the neck.
head:
  neck: [67.5, 0, 19.5]
  joints:
    - { joint: head_tilt, axis: [0, -1, 0], min: -1.31, max: 0.05, speed: 5.0, offset: [0, 0, 80] }
    - { joint: head_pan,  axis: [0, 0, 1],  min: -1.62, max: 1.62, speed: 5.0, offset: [0, 0, 0] }
    - { joint: head_nod,  axis: [0, -1, 0], min: -0.26, max: 0.78, speed: 5.0, offset: [0, 0, 0] }
  # Pose of the nose camera in the nod frame: optical axis along +x, image left +y, up +z.
  camera: [81.0, 0, -14.6]

camera:
  width: 208
  height: 160
  fov_x_deg: 56.9
  fov_y_deg: 45.2

# Distance sensors: position and viewing direction; `frame` is body or head (the nod frame).
psd:
  - { name: chest, frame: body, position: [120, 0, -40], direction: [1, 0, -0.35], min: 100, max: 900 }
  - { name: head,  frame: head, position: [75, 0, -8],   direction: [1, 0, 0],     min: 50,  max: 500 }

# Point masses for the centre of mass; `frame` is body, head, or a leg name (at its shoulder).
masses:
  - { name: trunk,   frame: body, position: [0, 0, 0],     mass_g: 1100 }
  - { name: head,    frame: head, position: [40, 0, 0],    mass_g: 330 }
  - { name: LF_leg,  frame: LF,   position: [0, 0, -50],   mass_g: 160 }
  - { name: RF_leg,  frame: RF,   position: [0, 0, -50],   mass_g: 160 }
  - { name: LH_leg,  frame: LH,   position: [0, 0, -55],   mass_g: 160 }
  - { name: RH_leg,  frame: RH,   position: [0, 0, -55],   mass_g: 160 }
