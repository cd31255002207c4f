fluids: [{name: w, density: 1000}]
bodies: [{shape: box, fluid: w, lower: [0, 0, 0], upper: [1, 1, 1]}]
resolution: {dx: 0.1}
end_time: 1
output: {directory: o, interval: 0.1}
