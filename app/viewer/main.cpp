// Temporary entry point until the viewer lands (issue 8 fills app/viewer).
#include <cstdio>
int main() { std::puts("dtf-viewer"); return 0; }
