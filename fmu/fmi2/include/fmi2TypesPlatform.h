/* FMI 2.0 platform types (FMI 2.0 standard, Sec. 2.1.2), written for aerowrench.
   Platform "default": opaque pointers, double reals, int integers and booleans. */
#ifndef fmi2TypesPlatform_h
#define fmi2TypesPlatform_h

#define fmi2TypesPlatform "default"

typedef void* fmi2Component;            /* one FMU instance */
typedef void* fmi2ComponentEnvironment; /* the master's environment pointer */
typedef void* fmi2FMUstate;             /* a saved internal state */
typedef unsigned int fmi2ValueReference;
typedef double fmi2Real;
typedef int fmi2Integer;
typedef int fmi2Boolean;
typedef char fmi2Char;
typedef const fmi2Char* fmi2String;     /* '\0' terminated, UTF-8 */
typedef char fmi2Byte;

#define fmi2True 1
#define fmi2False 0

#endif /* fmi2TypesPlatform_h */
