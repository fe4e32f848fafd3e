"""Geometric predicates and constructions over any number kernel (``float``, ``exact``, ``symbolic``).

Every function takes the kernel ``K`` first; points are ``(x, y)`` tuples of kernel numbers; an arc is
a piece is a :class:`Segment` ``(start, end)`` or an :class:`Arc` ``(center, start, end, ccw)``.  Distances are *squared* and compared with exactly given squared bounds
(``compare_sq``), so no decision ever takes a float square root.  Constructions that need √ use ``K.sqrt``.

Modules: :mod:`.predicates` (orientation, comparisons), :mod:`.pieces` (Segment, Arc), :mod:`.arcs` (angular
ranges, order along a piece), :mod:`.distances` (point/segment/arc distances), :mod:`.containment` (point in
polygon), :mod:`.circles` (crossings, tangents), :mod:`.polygons` (polygon and obstacle-region distances and point
location, wrap vertices), :mod:`.batch` (numpy interval filters).
"""

from . import batch
from .arcs import (arc_contains_direction, arc_contains_point_direction, arc_is_consistent, arc_parameter,
                   is_point_arc, piece_parameter, point_on_arc, point_on_piece)
from .circles import (arc_circle_crossings, arc_points_at_distance, bitangents, circle_circle_points,
                      piece_circle_crossings, piece_points_at_distance, point_on_segment_at_distance,
                      segment_circle_crossings, segment_params_at_distance, tangents_point_circle)
from .containment import point_in_polygon
from .distances import (arcs_meet, segment_meets_arc, sq_dist_arc_arc, sq_dist_piece_segment, sq_dist_point_arc,
                        sq_dist_point_piece, sq_dist_point_segment, sq_dist_segment_arc, sq_dist_segment_segment)
from .pieces import Arc, Segment
from .polygons import (ObstacleRegion, point_in_region, polygon_defect, polygon_orientation,
                       polygon_sectors_at, signed_area2, sq_dist_arc_polygon, sq_dist_arc_region,
                       sq_dist_point_polygon, sq_dist_point_region, sq_dist_segment_polygon, sq_dist_segment_region,
                       wrap_vertices)
from .predicates import (compare_sq, cross, dot, in_ccw_sweep, kmin, orientation, point_on_segment, points_equal,
                         segments_intersect, squared_distance)

__all__ = [
    "Arc", "ObstacleRegion", "Segment", "arc_circle_crossings", "arc_contains_direction", "arc_contains_point_direction",
    "arc_is_consistent", "arc_parameter", "arc_points_at_distance", "arcs_meet", "batch", "bitangents",
    "circle_circle_points", "compare_sq", "cross", "dot", "in_ccw_sweep", "is_point_arc", "kmin", "orientation",
    "piece_circle_crossings", "piece_parameter", "piece_points_at_distance", "point_in_polygon",
    "point_in_region", "point_on_arc", "point_on_piece", "point_on_segment", "point_on_segment_at_distance",
    "points_equal", "polygon_defect", "polygon_orientation", "polygon_sectors_at", "segment_circle_crossings",
    "segment_meets_arc", "segment_params_at_distance", "segments_intersect", "signed_area2", "sq_dist_arc_arc",
    "sq_dist_arc_polygon", "sq_dist_arc_region", "sq_dist_piece_segment", "sq_dist_point_arc", "sq_dist_point_piece", "sq_dist_point_polygon",
    "sq_dist_point_region", "sq_dist_point_segment", "sq_dist_segment_arc", "sq_dist_segment_polygon",
    "sq_dist_segment_region", "sq_dist_segment_segment", "squared_distance", "tangents_point_circle",
    "wrap_vertices",
]
