# a tetrahedron in Gu's .m format, with non-contiguous vertex ids
Vertex 10 0 0 0 {uv=(0 0)}
Vertex 20 1 0 0
Vertex 5 0 1 0
Vertex 7 0 0 1
Face 1 10 20 7
Face 2 20 5 7
Face 3 5 10 7
Face 4 10 5 20
Edge 10 20 {sharp}
