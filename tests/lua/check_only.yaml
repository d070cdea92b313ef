# For scripts that assert in their init: tick 1 runs the checks, tick 2 sits in finish.
world: {}
expect:
  - {tick: 1, calls: [init]}
  - {tick: 2, state: finish}
