-- A combo of a non-stop catch and a normal turn, exchanged for `other` from cycle 2 on: the
-- non-stop part holds the combo, the normal part lets it go.
catch = NonstopBehavior("catch")
function catch.init() catch.setState("hold") end
function catch.hold() catch.setState("finish") end
turn = Behavior("turn")
function turn.init() turn.setState("turning") end
function turn.turning() end
catchTurn = ComboBehavior("catchTurn", catch, turn)
inner = ComboBehavior("inner", catchTurn)
other = Behavior("other")
function other.init() other.setState("idle") end
function other.idle() end

function strategy()
  if memory.n == nil then memory.n = 0 end
  memory.n = memory.n + 1
  if memory.n == 1 or memory.n >= 6 then return inner end
  return other
end
