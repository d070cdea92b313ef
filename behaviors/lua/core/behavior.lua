-- The behaviour system of Jolly Pochie (ch. 5): Behavior, NonstopBehavior and ComboBehavior with
-- init/setState/one function per state, and the runner that applies the exchange rules. The host
-- loads this file first into every fresh state and drives it through the __trot table.
local M = {}

local info = {}      -- behaviour or combo -> its internals (kept out of the user's table)
local registry = {}  -- name -> behaviour or combo
local calls = {}     -- functions called this tick, reused so a tick allocates little
local callCount = 0
local clock = { now = 0.0 }

local function record(prefix, fn)
  callCount = callCount + 1
  calls[callCount] = prefix and (prefix .. "." .. fn) or fn
end

local function register(name, node, level)
  if type(name) ~= "string" or name == "" then
    error("a behaviour needs a non-empty name string", level + 1)
  end
  if registry[name] ~= nil then
    error(string.format("two behaviours named '%s'", name), level + 1)
  end
  registry[name] = node
end

local function define(name, nonstop)
  local b = {}
  register(name, b, 3)
  local i = { name = name, nonstop = nonstop, combo = false, state = nil, pending = nil,
              fresh = true, since = 0.0, where = trot.where(3) }
  info[b] = i
  -- Dot-call style (foo.setState("x")), as in the report, so these close over b.
  function b.setState(s)
    if type(s) ~= "string" then
      error(string.format("%s.setState: the state must be a string, got %s", name, type(s)), 2)
    end
    if type(rawget(b, s)) ~= "function" then
      error(string.format("%s.setState: unknown state '%s' (there is no function %s.%s)", name, s, name, s), 2)
    end
    i.pending = s
  end
  function b.state() return i.state end
  function b.timeInState() return clock.now - i.since end
  function b.terminated() return i.state == "finish" end
  -- The report's behaviours end in an empty finish; a behaviour may define its own.
  function b.finish() end
  return b
end

-- Not tail calls: define() counts stack levels to name the caller's file and line.
function M.Behavior(name)
  local b = define(name, false)
  return b
end
function M.NonstopBehavior(name)
  local b = define(name, true)
  return b
end

function M.ComboBehavior(...)
  local args = table.pack(...)
  local first = 1
  local name
  if type(args[1]) == "string" then
    name = args[1]
    first = 2
  end
  local parts = {}
  for k = first, args.n do
    local p = args[k]
    if info[p] == nil then
      error(string.format("ComboBehavior: part %d is %s, not a behaviour (used before it is defined?)",
        k - first + 1, p == nil and "nil" or type(p)), 2)
    end
    parts[#parts + 1] = p
  end
  if #parts == 0 then error("ComboBehavior needs at least one behaviour", 2) end
  if name == nil then
    local names = {}
    for k, p in ipairs(parts) do names[k] = info[p].name end
    name = table.concat(names, "+")
  end
  local c = {}
  register(name, c, 2)
  info[c] = { name = name, combo = true, parts = parts, index = 1 }
  function c.terminated() return M.terminated(c) end
  function c.part() return parts[info[c].index] end
  return c
end

function M.terminated(node)
  local i = info[node]
  if i.combo then return i.index == #i.parts and M.terminated(i.parts[i.index]) end
  return not i.fresh and i.state == "finish"
end

local function start(node)
  local i = info[node]
  if i.combo then
    i.index = 1
    start(i.parts[1])
  else
    i.fresh, i.state, i.pending, i.since = true, nil, nil, clock.now
  end
end

-- A combo moves to its next part once the running one has terminated, so the part about to run
-- decides whether the combo may be exchanged.
local function advance(i)
  while i.index < #i.parts and M.terminated(i.parts[i.index]) do
    i.index = i.index + 1
    start(i.parts[i.index])
  end
end

function M.exchangeable(node)
  local i = info[node]
  if i.combo then
    advance(i)
    return M.exchangeable(i.parts[i.index])
  end
  return not i.nonstop or M.terminated(node)
end

local function step(node, prefix)
  local i = info[node]
  if i.combo then
    advance(i)
    return step(i.parts[i.index], prefix and (prefix .. "." .. i.name) or i.name)
  end
  local fnName
  if i.fresh then
    fnName = "init"
  else
    fnName = i.state
    if fnName == nil then
      error(string.format("%s: behaviour '%s' has no state: its init did not call setState", i.where, i.name), 0)
    end
  end
  local fn = rawget(node, fnName)
  if type(fn) ~= "function" then
    error(string.format("%s: behaviour '%s' is in state '%s', which has no function %s.%s",
      i.where, i.name, fnName, i.name, fnName), 0)
  end
  record(prefix and (prefix .. "." .. i.name) or nil, fnName)
  -- A function that fails leaves the behaviour where it was, so the next good tick resumes it.
  i.pending = nil
  fn()
  i.fresh = false
  if i.pending ~= nil then
    i.state, i.pending, i.since = i.pending, nil, clock.now
  end
end

-- The running path, e.g. "guard_combo/guard_down", and the state of the innermost behaviour.
function M.path(node)
  local i = info[node]
  if i.combo then
    local inner, state = M.path(i.parts[i.index])
    return i.name .. "/" .. inner, state
  end
  return i.name, i.state or (i.fresh and "init" or "")
end

function M.lookup(name) return registry[name] end
function M.isBehavior(value) return info[value] ~= nil end

-- The runner: a root is a behaviour, which runs as it is, or a strategy function that returns
-- the behaviour (or its name) to run this cycle, subject to the exchange rules.
local runner = { root = nil, current = nil }

local function resolve(want)
  if type(want) == "string" then
    local b = registry[want]
    if b == nil then error(string.format("unknown behaviour '%s' (used before it is defined?)", want), 0) end
    return b
  end
  if info[want] == nil then
    error(string.format("the strategy returned %s, not a behaviour", want == nil and "nil" or type(want)), 0)
  end
  return want
end

function M.setRoot(root)
  if type(root) == "string" then
    local value = rawget(_G, root)
    if value == nil then value = registry[root] end
    if value == nil then error(string.format("root '%s' is neither a behaviour nor a strategy function", root), 0) end
    root = value
  end
  if type(root) ~= "function" and info[root] == nil then
    error("the root must be a behaviour or a strategy function", 0)
  end
  runner.root = root
end

function M.tick(now, world)
  clock.now = now
  for k = callCount, 1, -1 do calls[k] = nil end
  callCount = 0
  local root = runner.root
  if type(root) == "function" then
    local want = resolve(root(world))
    local current = runner.current
    if current == nil then
      runner.current = want
      start(want)
    elseif want ~= current then
      if M.exchangeable(current) then
        runner.current = want
        start(want)
      end
    elseif M.terminated(current) then
      -- The strategy chose a finished behaviour again: a new run of it.
      start(current)
    end
  elseif runner.current == nil then
    runner.current = root
    start(root)
  end
  step(runner.current, nil)
end

function M.running()
  if runner.current == nil then return "", "" end
  return M.path(runner.current)
end

function M.calls() return calls, callCount end

-- Hot reload: what survives a swap to fresh code (running behaviour, its state and time).
local function snapshot(node)
  local i = info[node]
  if i.combo then return { index = i.index, part = snapshot(i.parts[i.index]) } end
  return { state = i.state, since = i.since, fresh = i.fresh }
end

local function restore(node, s)
  local i = info[node]
  if type(s) ~= "table" then return false end
  if i.combo then
    if type(s.index) ~= "number" or s.index < 1 or s.index > #i.parts then return false end
    i.index = math.tointeger(s.index) or 1
    for k = 1, i.index - 1 do
      local p = info[i.parts[k]]
      if p.combo then p.index = #p.parts else p.fresh, p.state = false, "finish" end
    end
    return restore(i.parts[i.index], s.part)
  end
  i.state, i.since, i.fresh, i.pending = s.state, s.since or clock.now, s.fresh and true or false, nil
  return true
end

function M.export()
  if runner.current == nil then return nil end
  return { name = info[runner.current].name, snap = snapshot(runner.current) }
end

function M.import(carry, now)
  clock.now = now
  if type(carry) ~= "table" or type(carry.name) ~= "string" then return false end
  local node = registry[carry.name]
  if node == nil then return false end
  runner.current = node
  start(node)
  if not restore(node, carry.snap) then start(node) end
  return true
end

return M
