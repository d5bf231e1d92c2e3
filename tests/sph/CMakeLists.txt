# SPH engine tests (issue 3).
