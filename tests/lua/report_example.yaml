# The report's example: init, action01, finish, finish, ...; "action01" printed once.
world: {}
expect:
  - {tick: 1, behavior: foo, calls: [init], output: []}
  - {tick: 2, calls: [action01], output: [action01]}
  - {ticks: [3, 6], calls: [finish], output: [], state: finish}
