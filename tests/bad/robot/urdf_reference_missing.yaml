# A robot file naming a URDF that is not there (paths are relative to this file).
urdf: arms/missing.urdf
tip: tool0
