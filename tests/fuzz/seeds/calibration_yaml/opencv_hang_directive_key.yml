%YAML:1.0 a: 3
   b: d
.0
-
