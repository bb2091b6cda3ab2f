"""Ray tracing quadrics: rays, the closed cylinder in full, spheres, planes, a renderer.

Modules, one concept each:

- :mod:`~advgraphics.raytrace.rays` -- rays P(t) = E + tD, the :class:`Hit` result and
  :class:`Part`, the checks at the boundary.
- :mod:`~advgraphics.raytrace.cylinder` -- the closed finite cylinder: the exam's
  five-step algorithm as stated, and the robust vectorised version.
"""

from advgraphics.raytrace.cylinder import intersect_cylinder, intersect_cylinder_five_step
from advgraphics.raytrace.rays import Hit, Part

__all__ = ["Hit", "Part", "intersect_cylinder", "intersect_cylinder_five_step"]
