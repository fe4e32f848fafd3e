"""The obstacle-shape scenes of the per-kernel scene suite: every shape family the instance format admits, each a
small valid instance (radius 1, relaxed requirements: separation ≥ 2√3, clearance ≥ √5) whose agents must pass
round the shape.  Coordinates are integers or short decimals, so every kernel reads them exactly."""

# a 12-gon inscribed in the circle of radius 5 (Pythagorean points), centred at (c, 0)
def _twelve_gon(cx, cy):
    pts = [(5, 0), (4, 3), (3, 4), (0, 5), (-3, 4), (-4, 3), (-5, 0), (-4, -3), (-3, -4), (0, -5), (3, -4), (4, -3)]
    return [[cx + x, cy + y] for x, y in pts]


SCENES = {
    # two triangles, one of them thin: the agents swap sides past both
    "triangles": {
        "obstacles": [[[0, 0], [6, 0], [3, 5]], [[10, -2], [16, 1], [10, 3]]],
        "starts": [[3, -5], [13, -6]], "goals": [[3, 10], [13, 7]]},
    # a hexagon the two agents must pass to reach the other side
    "hexagon": {
        "obstacles": [[[2, -3], [5, -3], [6.5, 0], [5, 3], [2, 3], [0.5, 0]]],
        "starts": [[-3, -2], [-3, 2.5]], "goals": [[10, -2], [10, 2.5]]},
    # a 12-gon (convex, many vertices): paths wrap round several of its corners
    "twelve_gon": {
        "obstacles": [_twelve_gon(0, 0)],
        "starts": [[-8, 0], [0, 8.5]], "goals": [[8, 0], [0, -8.5]]},
    # an L: one agent must come out of the inner corner
    "l_shape": {
        "obstacles": [[[0, 0], [10, 0], [10, 2], [2, 2], [2, 10], [0, 10]]],
        "starts": [[5, 5], [-3, 5]], "goals": [[13, -3], [5, 13]]},
    # a U: an agent inside the notch must come out and round an arm
    "u_shape": {
        "obstacles": [[[0, 0], [12, 0], [12, 12], [9, 12], [9, 3], [3, 3], [3, 12], [0, 12]]],
        "starts": [[6, 7], [-4, 6]], "goals": [[6, -4], [16, 6]]},
    # a comb: three teeth; agents in the slots between them go round the comb to goals below its back
    "comb": {
        "obstacles": [[[0, 0], [20, 0], [20, 10], [18, 10], [18, 2], [11, 2], [11, 10], [9, 10], [9, 2], [2, 2],
                       [2, 10], [0, 10]]],
        "starts": [[5.5, 7], [14.5, 7]], "goals": [[5.5, -4], [14.5, -4]]},
    # a 2 × 2 block of touching squares and a square touching it at a corner (a grid map's cells): the shared
    # edges and the inner corner are not corners a path can bend round
    "touching_squares": {
        "obstacles": [[[0, 0], [2, 0], [2, 2], [0, 2]], [[2, 0], [4, 0], [4, 2], [2, 2]],
                      [[0, 2], [2, 2], [2, 4], [0, 4]], [[2, 2], [4, 2], [4, 4], [2, 4]],
                      [[4, 4], [6, 4], [6, 6], [4, 6]]],
        "starts": [[-3, 2], [2, -3]], "goals": [[7, 2], [2, 7.5]]},
    # two overlapping rectangles (a cross) and a triangle overlapping one arm
    "overlapping": {
        "obstacles": [[[0, 4], [12, 4], [12, 8], [0, 8]], [[4, 0], [8, 0], [8, 12], [4, 12]],
                      [[10, 6], [15, 6], [12.5, 10]]],
        "starts": [[1, 1], [11, 1]], "goals": [[11, 13.5], [1, 11]]},
    # a square ring (a polygon with a hole) with one agent inside the hole and two outside, each staying in its
    # component of the free space
    "hole": {
        "obstacles": [{"shell": [[0, 0], [14, 0], [14, 14], [0, 14]],
                       "holes": [[[2, 2], [12, 2], [12, 12], [2, 12]]]}],
        "starts": [[5, 5], [-4, -4], [18, 3]], "goals": [[9, 9], [18, 18], [-4, 18]]},
}

#: scenes small enough for the symbolic kernel in the fast suite
SYMBOLIC = ("triangles", "touching_squares", "hole")
