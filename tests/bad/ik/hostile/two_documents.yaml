poses: 1
---
poses: 2
