# 1000 short runs (2 s of simulated time each, SUMO seeds 1..1000) to measure the campaign
# driver's own overhead: scripts/campaign_overhead.sh.
name: overhead
scenarios:
  - files: short_pass.yaml
    sweep:
      duration: [2.0]
      expect: [timeout]
    seeds: 1000
