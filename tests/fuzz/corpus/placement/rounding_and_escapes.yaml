salient_placement: 1
plan: "a \"b\"\nc"
cylinders:
  - {x: 1, y: 2, radius: 0.00004}
  - {x: 1e300, y: 2, radius: 0.005, predicted_gain: -1e200}
