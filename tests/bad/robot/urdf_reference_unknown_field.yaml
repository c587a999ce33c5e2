# A URDF-reference robot file with a misspelt field.
urdf: with_options/urdf_triangle_inertia.urdf
tpi: l1
