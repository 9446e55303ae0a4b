// A -> B -> A with no guard.
#include "cycle-b.h"
