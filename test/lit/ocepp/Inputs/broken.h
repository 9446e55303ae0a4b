// A header with an error, included from include-stack.oce.
int from_header = missing_in_header;
