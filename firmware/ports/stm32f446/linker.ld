/* STM32F446RE: 512 KB flash, 128 KB SRAM (SRAM1 112 KB + SRAM2 16 KB, contiguous). */
MEMORY
{
    FLASH (rx)  : ORIGIN = 0x08000000, LENGTH = 512K
    RAM   (rwx) : ORIGIN = 0x20000000, LENGTH = 128K
}

ENTRY(Reset_Handler)

/* Stack reserved below the top of RAM: the link fails if data + bss + stack do not fit. */
_stack_size = 8K;
_estack = ORIGIN(RAM) + LENGTH(RAM);

SECTIONS
{
    .isr_vector : { KEEP(*(.isr_vector)) } > FLASH
    .text :
    {
        *(.text*)
        *(.rodata*)
        . = ALIGN(4);
    } > FLASH
    .ARM.exidx : { *(.ARM.exidx*) } > FLASH
    _sidata = LOADADDR(.data);
    .data :
    {
        _sdata = .;
        *(.data*)
        . = ALIGN(4);
        _edata = .;
    } > RAM AT > FLASH
    .bss (NOLOAD) :
    {
        _sbss = .;
        *(.bss*)
        *(COMMON)
        . = ALIGN(4);
        _ebss = .;
    } > RAM
    .stack (NOLOAD) :
    {
        . = ALIGN(8);
        . = . + _stack_size;
    } > RAM
    ASSERT(. <= _estack, "RAM: data + bss + stack do not fit in the F446's 128 KB")
}
