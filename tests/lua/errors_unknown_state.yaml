world: {}
expect:
  - {tick: 1, error: {contains: "unknown state 'nowhere'"}, file: {contains: errors_test.lua}, line: 4}
  - {tick: 2, error: {contains: "unknown state"}, line: 4}
