-- Behaviours that only walk: init enters the one state, "walk", which runs `walk(w)` with the
-- world on every tick. The caller makes the behaviour itself (walking.behavior(Behavior(name),
-- ...)), so that the behaviour system names the caller's file and line as where it was defined.
local M = {}

function M.behavior(b, walk)
  function b.init() b.setState("walk") end
  function b.walk() walk(world) end
  return b
end

return M
