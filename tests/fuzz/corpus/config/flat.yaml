log.level: debug
behavior.head_scan_period_s: 3.5
