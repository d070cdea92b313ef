# /etc/trot/robot.yaml: the robot's config layer (keys: trot-firmware --dump-config).
# Deploy it with `trot deploy ROBOT --config-only` after editing.
log:
  level: info
# An SPL robot network: robots at 10.0.T.P (team T, player P), the GameController broadcasting
# to 10.0.255.255. The game ports listen on every interface so the broadcasts arrive; team
# messages go to the broadcast address; return data goes to the GameController's own address.
network:
  bind_address: 0.0.0.0
  team_address: 10.0.255.255
