-- Soak attack: new code that does not parse.
soak = Behavior('soak'
