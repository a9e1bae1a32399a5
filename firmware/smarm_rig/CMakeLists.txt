# The rig's firmware (docs/rig.md, "Firmware"): an ATmega328P at 16 MHz (Arduino Uno or
# Nano), in C with avr-libc, built with Debian's gcc-avr when it is installed (the target
# smarm_rig_firmware makes smarm_rig.hex, in ALL), and a test that builds it and checks that
# it fits the chip. Without avr-gcc neither exists (CMake says so).
find_program(AVR_GCC avr-gcc)
find_program(AVR_OBJCOPY avr-objcopy)
find_program(AVR_SIZE avr-size)
if(NOT AVR_GCC OR NOT AVR_OBJCOPY OR NOT AVR_SIZE)
  message(STATUS "Firmware: no avr-gcc, avr-objcopy or avr-size (gcc-avr, binutils-avr, avr-libc): not built")
  return()
endif()

set(fw_source ${CMAKE_CURRENT_SOURCE_DIR}/smarm_rig.c)
set(fw_elf ${CMAKE_CURRENT_BINARY_DIR}/smarm_rig.elf)
set(fw_hex ${CMAKE_CURRENT_BINARY_DIR}/smarm_rig.hex)
# RIG_THERMISTOR=1: the larger build (floating point, log()), the one the size check holds.
set(fw_flags -mmcu=atmega328p -DF_CPU=16000000UL -DRIG_THERMISTOR=1 -Os -std=c11 -Wall -Wextra
             -Werror -ffunction-sections -fdata-sections -Wl,--gc-sections)
add_custom_command(OUTPUT ${fw_hex}
  COMMAND ${AVR_GCC} ${fw_flags} -o ${fw_elf} ${fw_source} -lm
  COMMAND ${AVR_OBJCOPY} -O ihex -R .eeprom ${fw_elf} ${fw_hex}
  DEPENDS ${fw_source}
  COMMENT "Firmware: smarm_rig.hex (avr-gcc)"
  VERBATIM)
add_custom_target(smarm_rig_firmware ALL DEPENDS ${fw_hex})

if(SMARM_BUILD_TESTS)
  # Builds the firmware afresh and holds its size to the chip: 32 KiB of flash less the
  # Uno's 512-byte bootloader, 2 KiB of RAM less 512 bytes for the stack.
  add_test(NAME firmware.builds
           COMMAND ${CMAKE_COMMAND} -DAVR_GCC=${AVR_GCC} -DAVR_OBJCOPY=${AVR_OBJCOPY}
                   -DAVR_SIZE=${AVR_SIZE} -DSOURCE=${fw_source}
                   -DWORK=${CMAKE_CURRENT_BINARY_DIR}/size-check "-DFLAGS=${fw_flags}"
                   -P ${CMAKE_CURRENT_SOURCE_DIR}/check_firmware.cmake)
  set_tests_properties(firmware.builds PROPERTIES LABELS firmware)
endif()
