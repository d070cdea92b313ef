-- The soak's good code: stands and scans for the ball.
soak = Behavior('soak')
function soak.init() soak.setState('run') end
function soak.run()
  trot.stand()
  trot.headScan(0)
  memory.good = (memory.good or 0) + 1
end
