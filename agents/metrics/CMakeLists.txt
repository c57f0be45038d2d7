# Convoy metrics (paper Eq. 5, Eq. 6, PTIC): owned by the metrics work.
