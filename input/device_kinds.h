/* device_kinds.h: the window's input devices as plain values, for code without SDL (the
 * cockpit model, its definition): which device --input chooses, and the state the devices are
 * in. input/devices.h (SDL's) works with them. */
#ifndef AUTOROT_INPUT_DEVICE_KINDS_H
#define AUTOROT_INPUT_DEVICE_KINDS_H

typedef enum input_choice {
    INPUT_CHOICE_AUTO = 0, /* the first game controller, else the first joystick, else keys */
    INPUT_CHOICE_KEYBOARD, /* no device */
    INPUT_CHOICE_JOYSTICK, /* joystick N (raw API), whatever it is */
    INPUT_CHOICE_GAMEPAD,  /* game controller N */
} input_choice;

typedef enum input_device_state {
    INPUT_DEVICE_NONE = 0,  /* keyboard only: nothing was asked, or nothing is plugged in */
    INPUT_DEVICE_OPEN,      /* a device drives the controls */
    INPUT_DEVICE_UNPLUGGED, /* the device went away: controls held, keyboard live */
} input_device_state;

#endif
