// The program each library is linked alone into (tests/CMakeLists.txt: link_alone_*): every
// object of the library's archive, with only the libraries it declares.
int main() {
  return 0;
}
