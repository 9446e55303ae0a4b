// A -> B -> A behind include guards: each header is read once.
#ifndef GUARDED_A_H
#define GUARDED_A_H
#include "guarded-b.h"
int from_a = 1;
#endif
