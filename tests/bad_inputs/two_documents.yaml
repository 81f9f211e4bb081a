duration_s: 2
---
duration_s: 3
