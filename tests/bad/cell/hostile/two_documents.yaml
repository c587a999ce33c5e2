equipment: 1
---
equipment: 2
