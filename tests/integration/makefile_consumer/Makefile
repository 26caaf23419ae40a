# Firmware-style Makefile build through pkg-config: no CMake, nothing from topogrid's tree but
# the programs' own sources.
#   make PKG_CONFIG_PATH=<prefix>/lib/pkgconfig OUT=<build dir>
# consumer_c (consumer.c, printf) is a host program; example_c (examples/c/main.c, through the
# port API: topogrid-port) builds for a host and, against a cross prefix, as firmware:
#   make CC=arm-none-eabi-gcc CXX=arm-none-eabi-g++ PROGRAMS=example_c PKG_CONFIG_PATH=... OUT=...
# The libraries are C++ inside, so the link is done by $(CXX).
CC ?= cc
CXX ?= c++
OUT ?= .
PROGRAMS ?= consumer_c example_c
HERE := $(dir $(lastword $(MAKEFILE_LIST)))
CFLAGS = -std=c99 -Wall -Wextra -Werror -pedantic -O2

all: $(addprefix $(OUT)/,$(PROGRAMS))

$(OUT)/consumer_c: $(HERE)../consumer/consumer.c
	$(CC) $(CFLAGS) $(shell pkg-config --cflags topogrid-c) -c -o $@.o $<
	$(CXX) $(LDFLAGS) -o $@ $@.o $(shell pkg-config --libs topogrid-c)

$(OUT)/example_c: $(HERE)../../../examples/c/main.c
	$(CC) $(CFLAGS) $(shell pkg-config --cflags topogrid-c topogrid-port) -c -o $@.o $<
	$(CXX) $(LDFLAGS) -o $@ $@.o $(shell pkg-config --libs topogrid-c topogrid-port)
