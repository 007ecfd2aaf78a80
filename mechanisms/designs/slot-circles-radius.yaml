name: dyad in a slot of two circles, the second of radius r
description: >-
  A planar 2R chain with unit links from the origin whose end point (x, y) must stay
  on a slot made of the unit circle about the origin and a circle of radius r about
  (1, 1), with r free in (0, 4) (run it with 'mmode design').  Expected, by hand: the
  two slot circles (centres sqrt(2) apart) are tangent where sqrt(2) = r + 1 or
  sqrt(2) = r - 1, r = sqrt(2) - 1 and r = sqrt(2) + 1 (minimal polynomials r^2 + 2r - 1
  and r^2 - 2r - 1, over Q(sqrt 2)); the second circle meets the dyad's reach, the disc
  of radius 2 about the origin, tangentially where sqrt(2) + r = 2 or r - sqrt(2) = 2,
  r = 2 - sqrt(2) and r = 2 + sqrt(2) (r^2 - 4r + 2), and passes through the base (the
  folded dyad, distance sqrt(2) from (1, 1)) at r = sqrt(2) (r^2 - 2).  mmode also lists
  r = sqrt(3), where the generic meeting's Groebner basis does not specialise (a
  candidate: the meeting points are (1/sqrt 2, -1/sqrt 2) and its mirror, x + y = 0; no
  change in the c-space is expected there).
variables: [c1, s1, c2, s2, x, y]
angles: [[c1, s1], [c2, s2]]
parameters:
  r: {from: 0, to: 4}
equations:
  - c1 + c2 - x
  - s1 + s2 - y
  - (x^2 + y^2 - 1) * ((x - 1)^2 + (y - 1)^2 - r^2)
