# Build the embedding example against the generated kernels (C99, libm only).
PHOTOTRI_C ?= ../../generated/c
CC ?= cc
CFLAGS ?= -std=c99 -O2 -Wall -Wextra -Wpedantic -Werror

embed: main.c $(PHOTOTRI_C)/model_point.c $(PHOTOTRI_C)/rotation.c
	$(CC) $(CFLAGS) -I$(PHOTOTRI_C) -o $@ main.c $(PHOTOTRI_C)/model_point.c $(PHOTOTRI_C)/rotation.c -lm

run: embed
	./embed

clean:
	rm -f embed

.PHONY: run clean
