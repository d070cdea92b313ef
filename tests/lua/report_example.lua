-- The report's example (Jolly Pochie, ch. 5): prints "action01" once; init, action01, finish, ...
foo = Behavior("foo")
function foo.init()
  foo.setState("action01")
end
function foo.action01()
  print("action01")
  foo.setState("finish")
end
function foo.finish()
end
