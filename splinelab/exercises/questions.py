"""The lessons' understanding questions, by key ``"<lesson>.<name>"``; shown by ``quiz(key)``.

Each wrong option and each typical wrong number says what the mistake is, not the answer.
"""

from __future__ import annotations

from math import sqrt

from ._kinds import Choice, Number

QUESTIONS = {
    # -- 00 What is a spline? -----------------------------------------------------------
    "00.interpolating": Choice(
        "Predict, then drag: you pull the middle one of the five points far up. What do the "
        "two curves of the first figure do, and why?",
        (
            "the interpolating curve goes all the way up to the point; the Bézier curve rises "
            "only part of the way, because each of its points is a weighted average of all "
            "five control points in which the middle one never gets the whole weight",
            "both reach the point: every curve through data passes through it",
            "the Bézier curve follows the point all the way and the interpolating curve only "
            "leans towards it",
            "the Bézier curve does not move at all: only its end points steer it",
        ),
        0,
        (
            "the Bézier curve is pulled up by a share of the drag only (for five points at "
            "most 6/16 of it, at t = ½), so it leans towards the point and never reaches it.",
            "only an interpolating curve is built to pass through its points; the Bézier "
            "curve approximates, except at its two ends.",
            "it is the other way round: the interpolating curve is the one that must pass "
            "through every point, the Bézier curve is only steered by the inner ones.",
            "the inner points steer it too: it leans towards the point you drag; only its two "
            "ends are pinned to the first and the last point.",
        ),
    ),
    "00.speed_jump": Choice(
        "A camera flies along a path whose join is G¹ but not C¹: the left piece arrives "
        "with velocity (2, 1), the right one leaves with (4, 2). What does a viewer of the "
        "film notice at the join, and why?",
        (
            "no turn, but a jolt: the camera suddenly moves twice as fast, because the unit "
            "tangents agree while the speeds |c′| differ",
            "a kink in the path: G¹ lets the direction jump",
            "nothing: a camera cannot tell G¹ from C¹",
            "the camera stops for an instant at the join",
        ),
        0,
        (
            "(4, 2) = 2·(2, 1): the same direction, twice the length. The drawn path is "
            "smooth, the motion along it is not.",
            "G¹ means the directions agree: the path has no kink; only the speed may jump.",
            "the camera moves with c′, not along the drawing: a jump in |c′| is a jump in "
            "speed that it feels, even where the path looks smooth.",
            "the velocity is (2, 1) on one side and (4, 2) on the other: it is never 0, so the "
            "camera never stops.",
        ),
    ),
    "00.local_control": Choice(
        "Why does dragging one point move the whole polynomial, but only a few pieces of "
        "the Catmull-Rom spline?",
        (
            "every coefficient of the polynomial depends on every point (one linear system "
            "mixes them all), while each Catmull-Rom piece is built from the four points "
            "nearest to it",
            "the polynomial has a higher degree, and a higher degree always makes a curve "
            "move more",
            "the spline only approximates the points, so it can ignore the ones far away",
            "the polynomial does not pass through the other points, so nothing holds it there",
        ),
        0,
        (
            "so a point far away is simply not among the spline's four points of a piece: "
            "that piece cannot move (exercise 2 counts them).",
            "it is not the degree: a single cubic through four points moves everywhere too. "
            "What matters is which points each part of the curve depends on.",
            "the Catmull-Rom spline interpolates, it passes through every point; it ignores "
            "far points because its pieces are built from near ones only.",
            "the polynomial does pass through the other points (the samples at them stay "
            "put); between them it still moves, because its coefficients changed.",
        ),
    ),
    # -- 01 Linear interpolation ----------------------------------------------------------
    "01.speed": Choice(
        "You add the midpoint of one segment as a new point: the drawn polygon stays the "
        "same. What happens to the dot's speed on the *other* segments, and why?",
        (
            "it grows by the factor N/(N − 1): t is now shared among N segments instead of "
            "N − 1, so each segment is crossed in a smaller share of t",
            "nothing: a segment's speed depends only on its own length",
            "it drops: the dot has one more point to pass",
            "only the split segment changes: its two halves are crossed at half the speed",
        ),
        0,
        (
            "the speed on segment i is (N − 1)|P_{i+1} − P_i|, and N − 1 is the number of "
            "segments: one more segment, a larger factor.",
            "the length is the same, but the share of t each segment gets, 1/(N − 1), is not: "
            "speed is length per share of t.",
            "the dot still has to cover the same polygon in t ∈ [0, 1]; every old segment now "
            "gets less of t, so it is crossed faster, not slower.",
            "every segment, old or new, gets the same share of t: each half is crossed at "
            "N·|P_{i+1} − P_i|/2, and every other segment speeds up too.",
        ),
    ),
    "01.continuity": Choice(
        "Where must P₁ lie for the polygon through P₀, P₁, P₂ to be C¹ at P₁, and why?",
        (
            "exactly at the midpoint of P₀ and P₂: the jump of the velocity at P₁ is "
            "(N − 1)(P₂ − 2P₁ + P₀), which is 0 only there",
            "anywhere on the line through P₀ and P₂",
            "anywhere with |P₁ − P₀| = |P₂ − P₁|",
            "nowhere: a polygon always has a corner at an inner point",
        ),
        0,
        (
            "both segments then have the same vector P₁ − P₀ = P₂ − P₁, so the same velocity: "
            "no jump, and the polygon is C¹ (it is a straight line traced at constant speed).",
            "between P₀ and P₂ on that line the direction agrees (G¹), but unequal segments "
            "get the same share of t: the speed jumps unless P₁ is half-way.",
            "equal lengths give equal speeds, but the direction still turns at P₁ unless the "
            "three points are also on one line.",
            "when P₁ is the midpoint of its neighbours there is no corner: the velocity is the "
            "same on both sides.",
        ),
    ),
    # -- 02 Polynomial interpolation ------------------------------------------------------
    "02.three_points": Choice(
        "With three points at t = 0, ½, 1 the slider sets the free coefficient a₃. Why "
        "does every position of the slider still pass through the three points?",
        (
            "any two of these cubics differ by a multiple of q(t) = t(t − ½)(t − 1), which is "
            "zero at all three nodes",
            "a₃ does not appear in the three point conditions",
            "the slider only changes how fast the curve is traced, not its shape",
            "numpy projects the curve back onto the points after every move",
        ),
        0,
        (
            "subtract two solutions: the difference is a cubic that is zero at 0, ½ and 1, so "
            "it is a multiple of q. Fix a₃, and a₀, a₁, a₂ follow from the three equations.",
            "a₃ enters every condition but the first with t_i³ (⅛ at ½, 1 at 1); the other "
            "coefficients change with it so that the three sums stay the same.",
            "the figure's curves have different shapes: they cross at the three points and "
            "bulge differently in between.",
            "nothing is projected: each curve solves the three equations exactly, for its own a₃.",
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
    "02.digits": Choice(
        "The Vandermonde matrix of your nodes has κ(A) = 10¹⁰. What does that tell you, "
        "and what does it not?",
        (
            "the coefficients X may lose up to about 10 of their 16 digits to rounding, "
            "because errors in P are amplified by up to κ(A); it says nothing about whether "
            "the interpolating polynomial itself is a good curve",
            "the curve will swing wildly between the nodes (Runge's phenomenon)",
            "the coefficients are 10¹⁰ times too large",
            "nothing in double precision: 16 digits absorb any κ",
        ),
        0,
        (
            "κ measures how sensitive the solution X is to its data; Runge's swing is a "
            "property of the exact polynomial, with or without rounding. Chebyshev nodes "
            "have a huge κ too and still give a good curve.",
            "Chebyshev nodes with N = 16 have κ(A) above 10¹⁰ and the curve converges; the "
            "swing comes from where the nodes are, not from κ.",
            "κ bounds the relative error of X, not its size: the error may be up to κ times "
            "the rounding of P.",
            "a relative error of 10⁻¹⁶ in P may grow to 10⁻⁶ in X: about log₁₀ κ = 10 digits "
            "are gone.",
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
