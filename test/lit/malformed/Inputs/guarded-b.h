// B -> A behind include guards; the one error of the cycle.
#ifndef GUARDED_B_H
#define GUARDED_B_H
#include "guarded-a.h"
int from_b = from_a;
#endif
