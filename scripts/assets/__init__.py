"""The pieces of scripts/make_assets.py, tandem's deterministic asset generator.

  linalg      4x4 homogeneous transforms and 3-vectors as plain tuples and lists
  mesh        closed triangle parts and the meshes made of them
  shapes      primitive parts: revolved profiles, boxes, ellipsoids, swept tubes
  objects     the objects and supports, their builders and their file headers
  mesh_files  OBJ and COLLADA text of a mesh
  panda       the Panda's published parameters and its collision envelopes
  panda_urdf  the Panda URDF text

Standard library only; every output is a pure function of this code.
"""
