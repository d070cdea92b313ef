-- Soak attack: new code whose top level never ends (the reload is refused in its budget).
while true do end
