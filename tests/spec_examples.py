"""The worked examples of the spec (section 5), verbatim: (text, symbols, confidences, tau_h)."""

EXAMPLES = [
    ("Go straight and take the second left", ["U", "U", "L"], [1, 1, 1], 1.0),
    ("Turn left and go straight", ["L", "U"], [1, 1], 1.0),
    ("Go forward till the end of the corridor and turn left", ["U*", "L"], [1, 1], 1.0),
    ("Go straight and take a right towards the kitchen on your right", ["U", "R"], [1, 1], 1.0),
    ("Take a right uhh I mean take a left and go straight", ["L", "U"], [0.375, 1], 0.6875),
    ("Go straight and err take the second left", ["U", "U", "L"], [1, 0.5, 0.5], 0.667),
    ("It's probably the first right", ["R"], [0.5], 0.5),
    ("Head left, I think, then straight on", ["L", "U"], [0.5, 1], 0.75),
    ("The lab is on your right", [], [], None),
]
