// Owning handles on meo objects (docs/ARCHITECTURE.md, "Handles"): each SafeHandle frees its object with
// that type's _free function exactly once, on Dispose or, when forgotten, on finalisation.
using System;
using System.Runtime.InteropServices;
using Microsoft.Win32.SafeHandles;

namespace Meo
{
    /// <summary>A meo_motion* (immutable; any thread may read it).</summary>
    public sealed class MotionHandle : SafeHandleZeroOrMinusOneIsInvalid
    {
        public MotionHandle() : base(true) { }
        protected override bool ReleaseHandle() { Native.meo_motion_free(handle); return true; }
    }

    /// <summary>A meo_session* (use it from one thread at a time).</summary>
    public sealed class SessionHandle : SafeHandleZeroOrMinusOneIsInvalid
    {
        public SessionHandle() : base(true) { }
        protected override bool ReleaseHandle() { Native.meo_session_free(handle); return true; }
    }

    /// <summary>A meo_model* (immutable, shared; sessions keep their own reference).</summary>
    public sealed class ModelHandle : SafeHandleZeroOrMinusOneIsInvalid
    {
        public ModelHandle() : base(true) { }
        protected override bool ReleaseHandle() { Native.meo_model_free(handle); return true; }
    }

    /// <summary>A meo_translator* (immutable, shared; sessions keep their own reference).</summary>
    public sealed class TranslatorHandle : SafeHandleZeroOrMinusOneIsInvalid
    {
        public TranslatorHandle() : base(true) { }
        protected override bool ReleaseHandle() { Native.meo_translator_free(handle); return true; }
    }

    /// <summary>A failed meo call: the status code and meo's own message (it names the file, line,
    /// argument or limit).</summary>
    public class MeoException : Exception
    {
        public Status Status { get; private set; }

        /// <summary>"MEO_ERROR_PARSE" etc., as meo_status_name gives it.</summary>
        public string StatusName { get; private set; }

        public MeoException(Status status, string message) : base(message)
        {
            Status = status;
            StatusName = Native.FromUtf8(Native.meo_status_name(status));
        }
    }

    /// <summary>The loaded library: its version, checked against the binding's.</summary>
    public static class Library
    {
        /// <summary>The C ABI version this binding was written for (MEO_VERSION_STRING).</summary>
        public const string BindingVersion = "0.1.0";

        /// <summary>meo_version() of the loaded libmeo.</summary>
        public static string Version { get { return Native.FromUtf8(Native.meo_version()); } }

        public static int VersionNumber { get { return Native.meo_version_number(); } }

        private static bool checked_;
        private static Native.LogFn logThunk_;  // kept alive while meo holds it (read by nothing else)
        private static readonly object logLock_ = new object();

        /// <summary>Receives meo's progress and warnings (level: 0 debug, 1 info, 2 warning, 3
        /// error), e.g. the spline standing in for a model that did not load; null stops it. Called
        /// on the thread that called into meo, during that call; keep it short, and do not let it
        /// throw (an exception is caught and dropped: it cannot cross meo's C frames).</summary>
        public static void SetLogCallback(Action<int, string> callback)
        {
            lock (logLock_)
            {
                if (callback == null)
                {
                    Native.meo_set_log_callback(null, IntPtr.Zero);
                    logThunk_ = null;
                    return;
                }
                Native.LogFn thunk = (level, message, user) =>
                {
                    try { callback(level, Native.FromUtf8(message)); }
                    catch (Exception) { }
                };
                Native.LogFn previous = logThunk_;
                logThunk_ = thunk;
                Native.meo_set_log_callback(thunk, IntPtr.Zero);
                GC.KeepAlive(previous);  // released only after meo stopped using it
            }
        }

        /// <summary>Throws when the loaded libmeo is not the version this binding was written for
        /// (DllNotFoundException when there is none; see bindings/csharp/README.md).</summary>
        public static void EnsureCompatible()
        {
            if (checked_) return;
            string v = Version;
            if (v != BindingVersion)
                throw new InvalidOperationException("the loaded libmeo is version " + v + "; this binding is for " + BindingVersion);
            checked_ = true;
        }
    }
}
