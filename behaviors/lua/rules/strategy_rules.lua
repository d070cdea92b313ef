-- Strategy switching on score and time (NUbots 3.4). The team edits this file, even during a
-- match (hot reload). Rules are tried in order; the first whose `when` holds picks the
-- strategy (one of normal, sweeper, aggressive, offensive, defensive, hold). `g` is world.game.
return {
  initial = "sweeper",  -- the coaches' choice before the match
  rules = {
    { name = "trailing late: all in",
      when = function(g) return not g.firstHalf and g.theirScore - g.ourScore >= 2 and g.secsRemaining < 300 end,
      strategy = "offensive" },
    { name = "trailing in the second half",
      when = function(g) return not g.firstHalf and g.theirScore > g.ourScore end,
      strategy = "aggressive" },
    { name = "leading late: hold",
      when = function(g) return not g.firstHalf and g.ourScore > g.theirScore and g.secsRemaining < 180 end,
      strategy = "hold" },
    { name = "leading by two",
      when = function(g) return g.ourScore - g.theirScore >= 2 end,
      strategy = "defensive" },
  },
}
