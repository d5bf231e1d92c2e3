# Solvers and pre-processors (issue 4).
