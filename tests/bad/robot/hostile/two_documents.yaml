joints: 1
---
joints: 2
