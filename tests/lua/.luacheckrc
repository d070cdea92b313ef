std = "lua54"
max_line_length = 130
read_globals = { "trot", "world", "Behavior", "NonstopBehavior", "ComboBehavior", "team", "penalty" }
globals = { "memory", "foo", "catch", "turn", "catchTurn", "inner", "other", "strategy", "unknownState", "check",
            "attackerTeam", "defenderTeam", "goalieTeam", "supporterTeam", "penaltyTeam" }
