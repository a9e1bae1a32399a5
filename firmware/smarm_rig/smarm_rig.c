/* smarm_rig: the firmware of an SMA-arm rig for SMArm Workbench (docs/rig.md).
 *
 * An ATmega328P at 16 MHz (Arduino Uno or Nano), in C with avr-libc, no Arduino core:
 *   - UART0 at 115200 baud 8N1 (U2X), the protocol of docs/rig.md, "Protocol";
 *   - the wire's MOSFET gate on OC1A (PB1, Arduino D9): Timer1 fast PWM at 4 kHz;
 *   - the joint's potentiometer on ADC0 (A0), an optional NTC thermistor on ADC1 (A1);
 *   - a 1 kHz tick (Timer2) that every 10 ms applies the voltage last commanded, samples the
 *     angle and temperature and sends `D <t_ms> <theta_deg> <temperature_C|nan> <voltage_V>`;
 *   - a watchdog of the PC: no command for 500 ms sets 0 V (a PC that died cannot leave the
 *     wire heating); over RIG_MAX_TEMPERATURE_C it sets 0 V and sends `E over temperature`.
 *
 * The rig's calibration is below (RIG_*): set it for your arm, or with -D on the make line.
 */
#include <avr/interrupt.h>
#include <avr/io.h>
#include <math.h>
#include <stdint.h>
#include <string.h>
#include <util/atomic.h>

#ifndef F_CPU
#define F_CPU 16000000UL
#endif

/* ---- Calibration (docs/rig.md, "Firmware") ------------------------------------------- */
#ifndef RIG_SUPPLY_MV
#define RIG_SUPPLY_MV 12000L /* the wire's supply, mV: full PWM duty */
#endif
#ifndef RIG_V_MAX_MV
#define RIG_V_MAX_MV 10000L /* the highest voltage the rig applies, mV (≤ the supply) */
#endif
#ifndef RIG_ADC_AT_ZERO
#define RIG_ADC_AT_ZERO 512 /* the pot's ADC count at θ = 0 */
#endif
#ifndef RIG_MDEG_PER_COUNT
#define RIG_MDEG_PER_COUNT 264L /* θ per ADC count, millidegrees (a 270° pot: 264) */
#endif
#ifndef RIG_THERMISTOR
#define RIG_THERMISTOR 0 /* 1: an NTC on A1 (to GND) with RIG_NTC_SERIES_OHM to 5 V */
#endif
#define RIG_NTC_R0_OHM 10000.0
#define RIG_NTC_T0_K 298.15
#define RIG_NTC_BETA 3950.0
#define RIG_NTC_SERIES_OHM 10000.0
#define RIG_MAX_TEMPERATURE_C 150.0
#define RIG_PC_WATCHDOG_MS 500
#define RIG_PERIOD_MS 10 /* 100 Hz */
#define RIG_VERSION "1.0"

#if RIG_V_MAX_MV > RIG_SUPPLY_MV
#error "RIG_V_MAX_MV must not exceed RIG_SUPPLY_MV"
#endif

/* ---- UART: interrupt-driven both ways ------------------------------------------------ */
#define RX_SIZE 64 /* powers of two */
#define TX_SIZE 128
static volatile uint8_t rx_buf[RX_SIZE], rx_head, rx_tail;
static volatile uint8_t tx_buf[TX_SIZE], tx_head, tx_tail;

static void uart_init(void) {
  /* U2X: UBRR = F_CPU / (8 · 115200) − 1 = 16 (117647 baud, 2.1 % fast: within 8N1's margin). */
  UCSR0A = _BV(U2X0);
  UBRR0 = 16;
  UCSR0B = _BV(RXEN0) | _BV(TXEN0) | _BV(RXCIE0);
  UCSR0C = _BV(UCSZ01) | _BV(UCSZ00); /* 8N1 */
}

ISR(USART_RX_vect) {
  const uint8_t c = UDR0;
  const uint8_t next = (uint8_t)((rx_head + 1) & (RX_SIZE - 1));
  if (next != rx_tail) { /* full: the byte is lost, and its line will be garbled */
    rx_buf[rx_head] = c;
    rx_head = next;
  }
}

ISR(USART_UDRE_vect) {
  if (tx_head == tx_tail) {
    UCSR0B &= (uint8_t)~_BV(UDRIE0);
    return;
  }
  UDR0 = tx_buf[tx_tail];
  tx_tail = (uint8_t)((tx_tail + 1) & (TX_SIZE - 1));
}

static void uart_put(char c) {
  const uint8_t next = (uint8_t)((tx_head + 1) & (TX_SIZE - 1));
  while (next == tx_tail) {
  } /* wait for room: a line is 40 bytes, the buffer three of them */
  tx_buf[tx_head] = (uint8_t)c;
  tx_head = next;
  UCSR0B |= _BV(UDRIE0);
}

static void uart_puts(const char* s) {
  while (*s) uart_put(*s++);
}

static int uart_get(void) {
  if (rx_head == rx_tail) return -1;
  const uint8_t c = rx_buf[rx_tail];
  rx_tail = (uint8_t)((rx_tail + 1) & (RX_SIZE - 1));
  return c;
}

/* ---- Numbers as text, without printf's float support --------------------------------- */
static void put_int(int32_t v) {
  char digits[11];
  uint8_t n = 0;
  uint32_t u = v < 0 ? (uint32_t)(-v) : (uint32_t)v;
  if (v < 0) uart_put('-');
  do {
    digits[n++] = (char)('0' + u % 10);
    u /= 10;
  } while (u);
  while (n) uart_put(digits[--n]);
}

/* v / 1000 with three decimals: 3250 → "3.250", −5 → "-0.005". */
static void put_milli(int32_t v) {
  if (v < 0) {
    uart_put('-');
    v = -v;
  }
  put_int(v / 1000);
  uart_put('.');
  const int32_t f = v % 1000;
  uart_put((char)('0' + f / 100));
  uart_put((char)('0' + f / 10 % 10));
  uart_put((char)('0' + f % 10));
}

/* A decimal ≥ 0 with up to three decimals, as thousandths ("3.25" → 3250); −1 if not one. */
static int32_t parse_milli(const char* s) {
  int32_t whole = 0, frac = 0;
  uint8_t digits = 0, decimals = 0;
  if (*s == '+') ++s;
  if (*s == '-') { /* a negative voltage: the rig clamps it to 0 */
    ++s;
    if (*s < '0' || *s > '9') return -1;
    while ((*s >= '0' && *s <= '9') || *s == '.') ++s;
    return *s ? -1 : 0;
  }
  for (; *s >= '0' && *s <= '9'; ++s, ++digits) {
    if (whole > 100000L) return -1;
    whole = whole * 10 + (*s - '0');
  }
  if (*s == '.') {
    for (++s; *s >= '0' && *s <= '9'; ++s, ++digits) {
      if (decimals < 3) {
        frac = frac * 10 + (*s - '0');
        ++decimals;
      }
    }
  }
  if (*s || digits == 0) return -1;
  while (decimals < 3) {
    frac *= 10;
    ++decimals;
  }
  return whole * 1000 + frac;
}

/* ---- PWM: the wire's voltage --------------------------------------------------------- */
#define PWM_TOP 3999 /* 16 MHz / 4000 = 4 kHz, 4000 steps */

static void pwm_init(void) {
  DDRB |= _BV(PB1); /* OC1A, D9: the MOSFET's gate */
  TCCR1A = _BV(COM1A1) | _BV(WGM11);
  TCCR1B = _BV(WGM13) | _BV(WGM12) | _BV(CS10); /* fast PWM, TOP = ICR1, no prescaler */
  ICR1 = PWM_TOP;
  OCR1A = 0;
}

/* The duty whose mean power on the wire is that of `mv` DC: P = d · V_s² / R = V² / R, so
 * d = (V / V_s)². Returns the voltage that duty stands for, mV (what the D line reports). */
static int32_t pwm_set_mv(int32_t mv) {
  if (mv < 0) mv = 0;
  if (mv > RIG_V_MAX_MV) mv = RIG_V_MAX_MV;
  /* In Q15 (1 = 32768) so that the square of a ratio of 1 fits 32 bits. */
  const uint32_t ratio_q15 = (uint32_t)(((uint32_t)mv << 15) / (uint32_t)RIG_SUPPLY_MV);
  const uint32_t duty_q15 = (ratio_q15 * ratio_q15) >> 15;
  uint32_t counts = (duty_q15 * (uint32_t)(PWM_TOP + 1)) >> 15;
  if (counts > PWM_TOP) counts = PWM_TOP;
  OCR1A = (uint16_t)counts;
  return mv;
}

/* ---- ADC ----------------------------------------------------------------------------- */
static void adc_init(void) {
  ADMUX = _BV(REFS0);                                        /* AVcc reference */
  ADCSRA = _BV(ADEN) | _BV(ADPS2) | _BV(ADPS1) | _BV(ADPS0); /* 125 kHz */
}

static uint16_t adc_read(uint8_t channel) {
  ADMUX = (uint8_t)(_BV(REFS0) | (channel & 0x07));
  ADCSRA |= _BV(ADSC);
  while (ADCSRA & _BV(ADSC)) {
  }
  return ADC;
}

/* The mean of four conversions: a little of the pot's noise out. */
static uint16_t adc_mean4(uint8_t channel) {
  uint16_t sum = 0;
  for (uint8_t i = 0; i < 4; ++i) sum += adc_read(channel);
  return (uint16_t)((sum + 2) / 4);
}

#if RIG_THERMISTOR
/* The NTC's temperature from its divider (B-parameter equation), °C. */
static double thermistor_C(uint16_t counts) {
  if (counts == 0 || counts >= 1023) return NAN; /* open or shorted */
  const double r = RIG_NTC_SERIES_OHM * (double)counts / (1023.0 - (double)counts);
  return 1.0 / (1.0 / RIG_NTC_T0_K + log(r / RIG_NTC_R0_OHM) / RIG_NTC_BETA) - 273.15;
}
#endif

/* ---- The tick ------------------------------------------------------------------------ */
static volatile uint32_t ms_since_start; /* since the last H or reset */
static volatile uint16_t ms_since_command;
static volatile uint8_t sample_due;
static volatile uint8_t ms_in_period;

static void tick_init(void) {
  TCCR2A = _BV(WGM21); /* CTC */
  TCCR2B = _BV(CS22);  /* /64: 250 kHz */
  OCR2A = 249;         /* 1 kHz exactly */
  TIMSK2 = _BV(OCIE2A);
}

ISR(TIMER2_COMPA_vect) {
  ++ms_since_start;
  if (ms_since_command < 0xffff) ++ms_since_command;
  if (++ms_in_period >= RIG_PERIOD_MS) {
    ms_in_period = 0;
    sample_due = 1;
  }
}

/* ---- The protocol -------------------------------------------------------------------- */
static int32_t pending_mv; /* the voltage last commanded: applied at the next sample */
static int32_t applied_mv; /* the voltage applied now */
static uint8_t faulted;    /* over temperature: 0 V until the next H */

static void send_hello(void) {
  uart_puts("HELLO smarm-rig " RIG_VERSION " ");
  put_milli(RIG_V_MAX_MV);
  uart_puts("\n");
}

static void restart(void) {
  pending_mv = 0;
  applied_mv = pwm_set_mv(0);
  faulted = 0;
  ATOMIC_BLOCK(ATOMIC_RESTORESTATE) {
    ms_since_start = 0;
    ms_since_command = 0;
    ms_in_period = 0;
    sample_due = 0;
  }
  send_hello();
}

static void heard_from_pc(void) {
  ATOMIC_BLOCK(ATOMIC_RESTORESTATE) { ms_since_command = 0; }
}

static void command(char* line) {
  if (line[0] == 'H' && line[1] == '\0') {
    restart();
  } else if (line[0] == 'S' && line[1] == '\0') {
    pending_mv = 0;
    heard_from_pc();
  } else if (line[0] == 'V' && line[1] == ' ') {
    const int32_t mv = parse_milli(line + 2);
    if (mv >= 0) {
      pending_mv = mv > RIG_V_MAX_MV ? RIG_V_MAX_MV : mv;
      heard_from_pc();
    }
  }
  /* Anything else is ignored, as the protocol says, and keeps no watchdog alive. */
}

static void sample(void) {
  uint32_t t_ms;
  uint16_t quiet_ms;
  ATOMIC_BLOCK(ATOMIC_RESTORESTATE) {
    t_ms = ms_since_start;
    quiet_ms = ms_since_command;
  }
  if (quiet_ms >= RIG_PC_WATCHDOG_MS) pending_mv = 0; /* the PC is gone */
  const int32_t theta_mdeg = ((int32_t)adc_mean4(0) - RIG_ADC_AT_ZERO) * RIG_MDEG_PER_COUNT;
#if RIG_THERMISTOR
  const double temp_C = thermistor_C(adc_mean4(1));
  if (!faulted && !isnan(temp_C) && temp_C > RIG_MAX_TEMPERATURE_C) {
    faulted = 1;
    uart_puts("E over temperature\n");
  }
#endif
  applied_mv = pwm_set_mv(faulted ? 0 : pending_mv);
  uart_puts("D ");
  put_int((int32_t)t_ms);
  uart_put(' ');
  put_milli(theta_mdeg);
  uart_put(' ');
#if RIG_THERMISTOR
  if (isnan(temp_C)) {
    uart_puts("nan");
  } else {
    put_milli((int32_t)lround(temp_C * 1000.0));
  }
#else
  uart_puts("nan");
#endif
  uart_put(' ');
  put_milli(applied_mv);
  uart_put('\n');
}

int main(void) {
  pwm_init(); /* 0 V first */
  uart_init();
  adc_init();
  tick_init();
  sei();
  restart();

  char line[40];
  uint8_t len = 0, overlong = 0;
  for (;;) {
    int c;
    while ((c = uart_get()) >= 0) {
      if (c == '\n') {
        if (len > 0 && line[len - 1] == '\r') --len;
        line[len] = '\0';
        if (!overlong) command(line);
        len = 0;
        overlong = 0;
      } else if (len < sizeof line - 1) {
        line[len++] = (char)c;
      } else {
        overlong = 1; /* dropped up to its end */
      }
    }
    if (sample_due) {
      sample_due = 0;
      sample();
    }
  }
}
