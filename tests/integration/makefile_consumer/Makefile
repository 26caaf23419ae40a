# Firmware-style Makefile build through pkg-config (no CMake):
#   make PKG_CONFIG_PATH=<prefix>/lib/pkgconfig OUT=<build dir>
# A cross build sets CC=arm-none-eabi-gcc and points PKG_CONFIG_PATH at the prefix it installed
# with the cortex-m4 preset. The libraries are C++ inside, so the link is done by $(CXX).
CC ?= cc
CXX ?= c++
OUT ?= .
CFLAGS = -std=c99 -Wall -Wextra -Werror -pedantic -O2 $(shell pkg-config --cflags topogrid)
LIBS = $(shell pkg-config --libs topogrid)
SRC = $(dir $(lastword $(MAKEFILE_LIST)))../consumer/consumer.c

$(OUT)/consumer_c: $(OUT)/consumer_c.o
	$(CXX) $(LDFLAGS) -o $@ $< $(LIBS)

$(OUT)/consumer_c.o: $(SRC)
	$(CC) $(CFLAGS) -c -o $@ $<
