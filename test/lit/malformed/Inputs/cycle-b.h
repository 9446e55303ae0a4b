// B -> A with no guard.
#include "cycle-a.h"
