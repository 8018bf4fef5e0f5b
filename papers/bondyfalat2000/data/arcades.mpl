## Definition of the objects in the model
seq(point(p.i),i=1..23),
map(x->plane(x), [H1,H2,H3,H4,H5,H6,H10,H11]),
seq(line(l.i),i=1..17):

## Incidence constraints: line, plane
OnObject(l1,H2),
OnObject(l1,H11),
OnObject(l2,H1),
OnObject(l7,H5),
OnObject(l8,H3),
OnObject(l8,H6),
OnObject(l12,H3),
OnObject(l12,H10),
OnObject(l11,H10),
OnObject(l15,H3),
OnObject(l15,H5):

## Incidence constraints: point, plane
op(map(OnObject, [p1,p2,p3,p4], H1)),
op(map(OnObject, [p3,p4,p5,p6,p7], H2)),
op(map(OnObject, [p6,p7,p10,p11,p12], H3)),
op(map(OnObject, [p6,p8,p9,p10], H4)),
op(map(OnObject, [p9,p10,p11,p12,p13,p14], H5)),
op(map(OnObject, [p11,p13,p15,p16], H6)),
op(map(OnObject, [p11,p12,p16,p17], H3)),
op(map(OnObject, [p16,p17,p18,p19], H3)),
op(map(OnObject, [p16,p19,p20,p23], H3)),
op(map(OnObject, [p20,p21,p22,p23], H10)),
op(map(OnObject, [p2,p4,p6,p10,p14], H11)):

## Incidence constraints: point, line
op(map(OnObject, [p4,p6], l1)),
op(map(OnObject, [p4,p3], l2)),
op(map(OnObject, [p6,p8], l3)),
op(map(OnObject, [p6,p10], l4)),
op(map(OnObject, [p8,p9], l5)),
op(map(OnObject, [p9,p10], l6)),
op(map(OnObject, [p11,p13], l7)),
op(map(OnObject, [p11,p16], l8)),
op(map(OnObject, [p13,p15], l9)),
op(map(OnObject, [p15,p16], l10)),
op(map(OnObject, [p20,p21], l11)),
op(map(OnObject, [p20,p23], l12)),
op(map(OnObject, [p21,p22], l13)),
op(map(OnObject, [p22,p23],l14)),
op(map(OnObject, [p10,p11,p12],l15)),
op(map(OnObject, [p16,p17,p23],l16)),
op(map(OnObject, [p18,p19,p20],l17)):

## Constraints of parallelism: plane, plane
ParallelConstraint(H5,H2),
ParallelConstraint(H4,H6),
ParallelConstraint(H6,H10):

## Constraints of parallelism: line, line
ParallelConstraint(l3,l6),
ParallelConstraint(l4,l5),
ParallelConstraint(l7,l10),
ParallelConstraint(l8,l9),
ParallelConstraint(l11,l14),
ParallelConstraint(l12,l13):

## Constraints of orthogonality: plane, plane
PerpendicularConstraint(H11,H3),
PerpendicularConstraint(H11,H2),
PerpendicularConstraint(H1,H2),
PerpendicularConstraint(H3,H2):

## Constraints of orthogonality: line, line
PerpendicularConstraint(l1,l2),
PerpendicularConstraint(l4,l6),
PerpendicularConstraint(l7,l9),
PerpendicularConstraint(l11,l12):
