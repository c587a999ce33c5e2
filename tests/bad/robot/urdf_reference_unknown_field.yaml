# A URDF-reference robot file with a misspelt field.
urdf: urdf_triangle_inertia.urdf
tpi: l1
