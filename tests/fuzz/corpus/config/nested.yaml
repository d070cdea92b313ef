cognition:
  period_ms: 40
motion:
  watchdog_ms: 300
