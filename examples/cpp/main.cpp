#include "actmap/version.hpp"

#include <iostream>

int main(int argc, char** argv) {
    std::cout << "actmap " << actmap::version() << (argc > 1 ? argv[1] : "") << "\n";
    return 0;
}
