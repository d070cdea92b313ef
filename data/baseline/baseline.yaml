# The baseline team: the Lua team (behaviors/lua) at this commit of the repository. It is the
# default opponent of `trot series` (team `baseline`), so that a later team is measured against a
# fixed earlier one. Move it on only deliberately, and say why in `reason`.
commit: bcfcf954dd965704c3be786b3292a186df1fd688
reason: >-
  The first baseline: the Lua team as it was when match metrics and series came in (NUbots
  formations and strategies, UChile roles and potential fields, Jolly Pochie shots), the team
  the later team-play and learning work starts from.
