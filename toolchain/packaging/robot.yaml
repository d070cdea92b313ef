# /etc/trot/robot.yaml: the robot's config layer (keys: trot-firmware --dump-config).
# Deploy it with `trot deploy ROBOT --config-only` after editing.
log:
  level: info
