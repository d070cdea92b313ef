-- luacheck configuration for the behaviour scripts (ctest: behaviors.luacheck).
std = "lua54"
max_line_length = 130
-- What the host provides.
read_globals = { "trot", "world", "Behavior", "NonstopBehavior", "ComboBehavior" }
globals = { "memory" }
files["main.lua"] = { globals = { "team", "penalty", "chooseStrategy" } }
