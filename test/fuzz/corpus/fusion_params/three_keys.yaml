method: paper
window: 3
kalman: {gate: 2.5}
