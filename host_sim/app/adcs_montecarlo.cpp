#include <cstdio>
int main() {
  std::fputs("adcs_montecarlo: not implemented yet\n", stderr);
  return 2;
}
