"""The lessons' understanding questions, by key ``"<lesson>.<name>"``; shown by ``quiz(key)``.

Each wrong option and each typical wrong number says what the mistake is, not the answer.
"""

from __future__ import annotations

from math import sqrt

from ._kinds import Choice, Number

QUESTIONS = {
    # -- 00 What is a spline? -----------------------------------------------------------
    "00.interpolating": Choice(
        "Five points drive both curves of the first figure. Which of the five does the "
        "Bézier curve pass through, wherever you drag them?",
        (
            "all five",
            "only the first and the last",
            "none of them",
            "the middle one only",
        ),
        1,
        (
            "that is what an interpolating curve does; drag the middle point and see the "
            "Bézier curve only lean towards it.",
            "an approximating curve is steered by the inner points; only its ends are "
            "pinned to the data.",
            "look at the two ends of the Bézier curve while you drag the end points.",
            "the middle point pulls on the curve like a magnet, but the curve does not reach it.",
        ),
    ),
    "00.speed_jump": Number(
        "At a join the left piece arrives with velocity (2, 1) and the right piece leaves "
        "with velocity (4, 2). The join is G¹ but not C¹. By what factor does the speed "
        "|c′| jump at the join (right speed divided by left speed)?",
        2.0,
        "the directions agree, and (4, 2) = 2·(2, 1), so the speed doubles.",
        mistakes=(
            (0.5, "that is the left speed divided by the right one."),
            (1.0, "the directions agree, but compare the lengths of the two vectors."),
        ),
    ),
    "00.local_control": Choice(
        "A designer drags one point of a long road. Which kind of curve keeps the rest of "
        "the road where it was?",
        (
            "one polynomial through all the points",
            "a spline with local control, such as Catmull-Rom",
            "any interpolating curve",
        ),
        1,
        (
            "every coefficient of the polynomial depends on every point: the whole road "
            "moves (left panel of the control figure).",
            "each piece depends only on the points near it, so far pieces stay put.",
            "the polynomial interpolates too, and it moves everywhere: interpolation and "
            "local control are different properties.",
        ),
    ),
    # -- 01 Linear interpolation ----------------------------------------------------------
    "01.speed": Number(
        "The polygon through P₀ = (0, 0), P₁ = (3, 4), P₂ = (3, 5) shares t evenly between "
        "its two segments. What is the speed |c′(t)| on the first segment?",
        10.0,
        "the first segment has length 5 and is covered while t runs over a half, so "
        "|c′| = (N − 1)·|P₁ − P₀| = 2·5 = 10.",
        mistakes=(
            (5.0, "that is the segment's length; it is covered in half of the time t."),
            (
                2.5,
                "the segment is covered in half the time, so the speed is larger, not "
                "smaller, than its length.",
            ),
            (
                7.0,
                "the speed is the length of the velocity vector, not the sum of its coordinates.",
            ),
        ),
    ),
    "01.continuity": Choice(
        "Three neighbouring points P₀, P₁, P₂ of a polygon are not on one line. How smooth "
        "is the piecewise linear curve at P₁?",
        ("C⁰ only", "C¹", "G¹ but not C¹", "not even continuous"),
        0,
        (
            "no gap, but the velocity (N − 1)(Pᵢ₊₁ − Pᵢ) changes direction at P₁.",
            "C¹ needs equal velocities on both sides; the two segments point in different "
            "directions.",
            "G¹ needs at least the directions to agree; the polygon has a corner at P₁.",
            "each segment starts where the previous one ended: there is no gap.",
        ),
    ),
    # -- 02 Polynomial interpolation ------------------------------------------------------
    "02.three_points": Choice(
        "How many cubics (4 coefficients per coordinate) pass through three given points at "
        "t = 0, ½, 1?",
        ("none", "exactly one", "infinitely many", "exactly four"),
        2,
        (
            "three conditions never contradict four unknowns here: the quadratic through "
            "the points is one solution.",
            "three equations leave one coefficient per coordinate free (the slider of the figure).",
            "three equations, four unknowns: a one-parameter family, one cubic per value of a₃.",
            "the free coefficient can take any value, not four.",
        ),
    ),
    "02.singular_slope": Number(
        "The three points sit at t = 0, ½, 1 and the velocity is given at t = s. For one value "
        "of s between 0 and ½ the 4 × 4 system has no unique solution. Which (three "
        "decimals)? Hint: which cubic vanishes at all three nodes?",
        (3 - sqrt(3)) / 6,
        "q(t) = t(t − ½)(t − 1) passes through zero at the three nodes, and "
        "q′(s) = 3s² − 3s + ½ = 0 at s = (3 ± √3)/6; there q can be added to any solution "
        "without changing a single condition.",
        tolerance=2e-3,
        mistakes=(
            (0.5, "at s = ½ the system is the lesson's and is regular: q′(½) = −¼ ≠ 0."),
            ((3 + sqrt(3)) / 6, "that one is between ½ and 1; the question asks for the other."),
            (0.25, "solve q′(s) = 0 for the cubic q that vanishes at all three nodes."),
        ),
    ),
    "02.digits": Number(
        "The Vandermonde matrix of your nodes has condition number κ(A) = 10¹⁰. About how "
        "many of the 16 significant digits of a float can you still trust in the "
        "coefficients X?",
        6.0,
        "about log₁₀ κ = 10 digits are lost, so about 16 − 10 = 6 remain.",
        tolerance=0.5,
        mistakes=(
            (10.0, "that is the number of digits lost, not the number left."),
            (16.0, "rounding errors in P are amplified by up to κ(A) in X."),
        ),
    ),
    # -- 03 Bézier curves -----------------------------------------------------------------
    "03.hodograph_shift": Choice(
        "You move every control point of a Bézier curve by the same vector v. What happens "
        "to its hodograph c′(t), and why?",
        (
            "it moves by v, like the curve",
            "it moves by N·v: each of its control points carries the factor N",
            "nothing: its control points are the scaled edges N(Pᵢ₊₁ − Pᵢ), and v cancels in "
            "every difference",
            "it turns: the edges change direction when the points move",
        ),
        2,
        (
            "the hodograph's control points are differences of control points; "
            "(Pᵢ₊₁ + v) − (Pᵢ + v) = Pᵢ₊₁ − Pᵢ.",
            "the factor N multiplies the edges, and the edges do not change.",
            "a translation changes where the curve is, not how it moves: every edge "
            "Pᵢ₊₁ − Pᵢ, and so every control point of c′, stays the same.",
            "all points move by the same v, so every edge keeps its direction and length; "
            "a rotation would turn them.",
        ),
    ),
    "03.elevated_speed": Choice(
        "You elevate a cubic Bézier curve to degree 4: the curve stays the same, but the "
        "new first leg Q₁ − Q₀ is shorter than P₁ − P₀. What happens to the speed |c′(0)|, "
        "and why?",
        (
            "it drops to ¾ of the old speed, like the leg",
            "it stays: Q₁ − Q₀ = ¾ (P₁ − P₀), and c′(0) = 4(Q₁ − Q₀) = 3(P₁ − P₀)",
            "it grows by 4/3: the factor is now the degree 4",
            "the leg does not change: elevation keeps Q₁ = P₁",
        ),
        1,
        (
            "the curve is the same, so its velocity is the same; the leg shrinks, but the "
            "factor in front of it grows from 3 to 4.",
            "the same curve has the same derivative; the factor N grows exactly as much as "
            "the leg shrinks, Q₁ = ¼ P₀ + ¾ P₁.",
            "the factor is 4 now, but it multiplies the shorter leg ¾ (P₁ − P₀).",
            "Q₁ = (1/4) P₀ + (3/4) P₁ lies on the first leg, a quarter of the way back towards P₀.",
        ),
    ),
    "03.global": Choice(
        "You drag the inner control point P₁ of a cubic Bézier curve by a vector d. Where "
        "and how far does the point c(t) move?",
        (
            "by d near P₁ and not at all elsewhere",
            "by B₁³(t)·d: every point except the two ends moves in the direction d, most at "
            "t = 1/3, by 4/9 of d",
            "by d everywhere: the whole curve moves with P₁",
            "only the points with t < 1/2, the half nearest P₁",
        ),
        1,
        (
            "the weight B₁³ is positive on the whole of (0, 1): no part of the curve is "
            "left alone, which is global control.",
            "c(t) is linear in the points, so it moves by P₁'s weight times d; "
            "B₁³(t) = 3t(1 − t)² is positive inside (0, 1) and largest at t = 1/3.",
            "only a weight of 1 would move c(t) by all of d; B₁³ stays below 4/9, and it "
            "is 0 at the ends, which stay put.",
            "B₁³ is small near t = 1 but not zero: those points move too, a little.",
        ),
    ),
    # -- 04 Cardinal splines and Catmull-Rom ------------------------------------------------
    "04.segments_moved": Choice(
        "You move one point Pⱼ of a long cardinal spline. Why do four segments change, "
        "and not just the two that meet at Pⱼ?",
        (
            "it is not four: only the two segments that meet at Pⱼ change",
            "every segment changes a little: the tangents are solved for together",
            "Pⱼ is also in the tangents mⱼ₋₁ and mⱼ₊₁ of its neighbours, and each of those "
            "tangents steers a segment on its far side",
            "three change: the two at Pⱼ and the next one, since the curve runs forwards",
        ),
        2,
        (
            "the tangent at a neighbour, mⱼ₊₁ = k(Pⱼ₊₂ − Pⱼ), contains Pⱼ, and it is the "
            "start tangent of segment j + 1.",
            "that is the C² spline of lesson 06, whose tangents solve one system; the "
            "cardinal tangents each use two points only.",
            "segment i depends on Pᵢ₋₁ … Pᵢ₊₂; Pⱼ is an end point of segments j − 1 and j and "
            "a steering point (through mⱼ₋₁ = k(Pⱼ − Pⱼ₋₂), mⱼ₊₁ = k(Pⱼ₊₂ − Pⱼ)) of "
            "segments j − 2 and j + 1.",
            "the construction is symmetric: Pⱼ sits in mⱼ₋₁ as well as in mⱼ₊₁, one "
            "segment further on each side.",
        ),
    ),
    "04.tension": Choice(
        "Some software offers a cardinal spline with a *tension* c instead of the strain "
        "k, with k = (1 − c)/2. Predict, then try it in the first figure (k = 0): what does "
        "the curve become at full tension, c = 1, and why?",
        (
            "the control polygon: every tangent is 0, so each segment runs straight from P_i "
            "to P_{i+1}, stopping at every point",
            "the same curve: tension changes only how fast it is traced",
            "a curve that swings further past each point than Catmull-Rom",
            "the straight line from the first point to the last",
        ),
        0,
        (
            "k = 0 makes m_i = k (P_{i+1} − P_{i−1}) = 0: a Hermite segment with zero end "
            "tangents is the straight segment, traced with speed 0 at both ends.",
            "the tangents are part of the shape: a Hermite segment with other tangents is "
            "another curve, not the same one traced faster.",
            "that is what negative tension (k > ½) does: longer tangents overshoot.",
            "the spline still interpolates every point; only its segments straighten.",
        ),
    ),
    "04.c2": Choice(
        "Is a Catmull-Rom spline C² at its joins?",
        (
            "yes, always",
            "in general no: the second derivative jumps; it is C² only for special points",
            "never, whatever the points",
            "only when the curve is closed",
        ),
        1,
        (
            "the segments share the point and the tangent, nothing more: compute c″ from "
            "both sides of a join.",
            "each segment has only four conditions (two points, two tangents); none is "
            "spent on c″, so it jumps unless the points happen to agree.",
            "points evenly spaced on a line give a straight line at constant speed, which "
            "is C² (c″ = 0 on both sides).",
            "closing the curve changes the ends, not the conditions at each join.",
        ),
    ),
    # -- 05 Camera paths and rollercoasters -------------------------------------------------
    "05.gauss_digits": Choice(
        "The speed |c′| of a cubic segment is the square root of a quartic, not a "
        "polynomial, so no Gauss-Legendre rule gets its length exactly. Predict, then run "
        "the cell below: what happens to the error of the length when the rule goes from "
        "5 to 10 nodes?",
        (
            "where the speed stays well away from 0, it falls by orders of magnitude (the "
            "correct digits grow by half or more); where the speed nearly vanishes inside "
            "the segment, not even one digit is gained",
            "the error halves, since there are twice as many samples",
            "the error becomes 0: 10 nodes are exact up to degree 19, which covers a cubic",
            "nothing changes: an integrand that is not a polynomial gets no better",
        ),
        0,
        (
            "a smooth speed is close to polynomials of high degree, and n nodes are exact up "
            "to degree 2n − 1: each added node divides the error by about the same factor, "
            "so five more nodes buy several digits. Near a cusp |c′| has a sharp dip that no "
            "polynomial of modest degree follows; sl.arc_length splits a segment at such a dip "
            "and halves the pieces until their estimates agree.",
            "a rule of fixed order gains a fixed factor when n doubles (the trapezoid rule's "
            "error falls like 1/n², a factor 4); the degree Gauss-Legendre is exact for grows "
            "with n, so it gains a factor per added node.",
            "the cubic is the curve; the integrand is its speed |c′|, a square root, which "
            "no polynomial matches exactly.",
            "exactness for polynomials makes the rule accurate for anything close to one: "
            "the smooth speeds of the cell gain many digits.",
        ),
    ),
    "05.newton_converges": Choice(
        "Newton's method for s(t) = s, started at t = s / L, needs only three or four steps "
        "on the track's segments. Why, and what happens if the speed nearly vanishes "
        "somewhere in the segment?",
        (
            "s(t) increases with slope |c′(t)| and bends little, so each step about squares "
            "the error (quadratic convergence); where |c′| is nearly 0 a step divides by "
            "almost nothing and can throw t far out of [0, 1]",
            "each step halves the interval that holds the answer, like bisection, so it "
            "converges from any start",
            "s(t) is a straight line in t, so the first step is already exact",
            "Newton's method converges for every increasing function, whatever the start",
        ),
        0,
        (
            "the error after a step is about s″/(2s′) times the square of the error before: "
            "small when the speed |c′| = s′ is large and changes slowly. The cell below shows "
            "the squares, then one step near a cusp that lands at t ≈ 3.2, far outside [0, 1].",
            "that is bisection, which gains one binary digit a step and never leaves its "
            "interval; Newton follows the tangent and gains digits much faster, but has no "
            "interval to keep it in.",
            "s(t) is linear only at constant speed, where the first guess s / L is already "
            "the answer; the track's speed changes along each segment.",
            "an increasing function with a nearly flat stretch sends the tangent's zero far "
            "away: the cell below shows one step that leaves [0, 1].",
        ),
    ),
    "05.centripetal": Choice(
        "How smooth is the centripetal Catmull-Rom spline at a join?",
        (
            "C¹ in its own knot parameter; G¹ when its segments are run with the uniform t "
            "of the figures",
            "only C⁰: its joins are broken",
            "C² in any parameter",
            "C¹ in the uniform t, but only G¹ in its own knot parameter",
        ),
        0,
        (
            "in the knot parameter the pieces share point and velocity; stretching each "
            "segment to the same share of t rescales the velocities differently.",
            "the direction never jumps: the curve is smooth to the eye (G¹).",
            "like every cardinal spline its second derivative jumps at the joins.",
            "it is the other way round: the knots were chosen for the segments, and the "
            "uniform t rescales each segment by its own interval.",
        ),
    ),
    # -- 06 C² curves -------------------------------------------------------------------------
    "06.trilemma": Choice(
        "The uniform cubic B-spline is C² and has local control. Which of the three wishes "
        "of section 1 does it give up?",
        (
            "passing through the points",
            "local control",
            "C² joins",
            "none: it has all three",
        ),
        0,
        (
            "it approximates: the curve passes near the control points, not through them "
            "(each point of the curve blends four of them).",
            "each control point acts on at most four segments: dragging one leaves the far "
            "segments exactly where they were.",
            "its basis functions are C² piecewise cubics, so every curve made of them is C².",
            "a cubic spline can have two of the three, never all three: the natural spline "
            "pays with global control, Catmull-Rom with C².",
        ),
    ),
    "06.nonzero": Choice(
        "Inside one knot span of a cubic B-spline (simple knots) at most four basis "
        "functions are non-zero, whatever the number of control points. Why four?",
        (
            "each N_{i,3} is non-zero on four spans only, [u_i, u_{i+4}): the one span j "
            "lies in the support of just N_{j-3} … N_j",
            "because the weights must sum to 1",
            "because the knots are equally spaced",
            "because a cubic has four coefficients, so four numbers fix each piece",
        ),
        0,
        (
            "N_{i,0} lives on one span, each step of the recursion adds one: p + 1 spans "
            "for degree p, so p + 1 functions overlap any span.",
            "a partition of unity could spread the 1 over any number of functions: it says "
            "how much, not how many.",
            "the count is the same for any non-decreasing knots: it comes from the supports, "
            "not from the spacing.",
            "four numbers would fix a piece, but four control points could still be four of "
            "many that all act; what stops the others is that their functions vanish there.",
        ),
    ),
    "06.corner": Choice(
        "Repeat an inner knot of a cubic B-spline three times. What happens to the curve "
        "there, and why?",
        (
            "it passes through a control point and may turn a corner: each repetition takes "
            "one continuous derivative away, C^(3 − 3) = C⁰",
            "nothing: every piece is still a cubic, so the curve stays C²",
            "it breaks into two pieces that need not meet",
            "it keeps a tangent, C¹, and only the curvature jumps",
        ),
        0,
        (
            "at a knot of multiplicity m a degree-p B-spline is C^(p − m); with m = p only "
            "one basis function is non-zero at the knot, so the curve is at its control "
            "point there.",
            "the pieces are cubics, but where they meet is the knots' business: a repeated "
            "knot removes a span and a derivative with it.",
            "that takes one more copy, m = p + 1 = 4: then the curve is C^(−1), two curves.",
            "C¹ is a double knot, C^(3 − 2); the third copy costs the tangent too.",
        ),
    ),
    "06.arc_weight": Choice(
        "Why must the middle weight of an exact circular arc be cos(θ/2), less than 1, "
        "and not the 1 of the polynomial Bézier curve?",
        (
            "c(½) = (M + w P₁)/(1 + w) divides the segment from the chord's midpoint M "
            "(at distance cos(θ/2) from the centre) to P₁ (at 1/cos(θ/2)); only w = cos(θ/2) "
            "puts it at distance 1, on the circle",
            "the three weights must add up to 1 for the curve to stay in the convex hull",
            "any weight draws the circle; cos(θ/2) only makes the arc run at constant speed",
            "the weight sets the radius, and cos(θ/2) is that of the unit circle",
        ),
        0,
        (
            "with w = 1 the point c(½) is the midpoint of M and P₁, at (cos + 1/cos)/2 ≥ 1 of "
            "the half angle: the parabola bulges outside the circle; a smaller w pulls it in.",
            "the weights need not sum to anything: the denominator Σ w_i B_i divides them out.",
            "only one weight gives the circle (the readout of the figure's radial error drops "
            "to rounding at that weight alone), and even then the speed is not constant.",
            "the radius comes from the control points; the weight only moves c(½) between M "
            "and P₁.",
        ),
    ),
    "06.kb_tension": Choice(
        "A Kochanek–Bartels spline with C = B = 0 gets the tension T = −1 at every point. "
        "Predict, then set it in the figure: what happens, compared with Catmull-Rom (T = 0)?",
        (
            "the tangents double (k = (1 − T)/2 = 1): the curve swings wider past every point "
            "and can loop at a sharp turn",
            "nothing: tension acts only together with continuity or bias",
            "the segments straighten into the control polygon",
            "the curve no longer passes through the points",
        ),
        0,
        (
            "with C = B = 0 both tangents are (1 − T)/2 (P_{i+1} − P_{i−1}); T = −1 gives "
            "twice Catmull-Rom's, and longer tangents overshoot.",
            "with C = B = 0 the tangent is (1 − T)/2 (P_{i+1} − P_{i−1}): T alone scales it.",
            "that is T = 1 (k = 0); negative tension lengthens the tangents instead.",
            "the segments still join the points; tension, continuity and bias shape only the "
            "tangents.",
        ),
    ),
}
