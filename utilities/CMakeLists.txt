# Post-processing utilities (issue 6).
