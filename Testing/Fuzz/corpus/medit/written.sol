MeshVersionFormatted 2

Dimension 2

# field SolAtVertices 1: Metric
# field SolAtVertices 2: Solution
SolAtVertices
9
2 3 1
1 0 1 0
1.5 0 1 0.5
2 0 1 1
2 0 1.5 2
2 0 2 3
1.5 0 2 2.5
1 0 2 2
1 0 1.5 1
1.5 0 1.5 1.5

End
