name: big
units: {length: mm, angle: deg}
leg_length: [400, 900]
generator: {type: npod, legs: 1000000000, base_radius: 500, platform_radius: 300, twist: 10}
home: {position: [0, 0, 600], orientation: {axis_angles: [90, 90, 90]}}
