// Includes the .oce that includes it, with no guard: A -> B -> A.
#include "../include-cycle.oce"
