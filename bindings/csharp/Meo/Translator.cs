// Translator and model handles (include/meo/meo_model.h): immutable, shareable configurations; a
// session keeps its own reference, so disposing one a session uses is safe.
using System;

namespace Meo
{
    public sealed class Translator : IDisposable
    {
        internal readonly TranslatorHandle Handle;

        private Translator(TranslatorHandle h) { Handle = h; }

        internal TranslatorHandle Live()
        {
            if (Handle.IsClosed || Handle.IsInvalid) throw new ObjectDisposedException("Meo.Translator");
            return Handle;
        }

        /// <summary>The offline rule translator (docs/NATURAL_LANGUAGE.md).</summary>
        public static Translator Rules() { return Create("rules", null, null, null); }

        /// <summary>An OpenAI-compatible endpoint. null / 0 take MEO_LLM_BASE_URL, MEO_LLM_MODEL,
        /// MEO_LLM_API_KEY (or OPENAI_API_KEY) and the defaults (temperature 0.2, 60 s per request,
        /// 180 s for all retries). MeoException Unsupported when libmeo has no LLM module.</summary>
        public static Translator Llm(string baseUrl = null, string model = null, string apiKey = null, double temperature = 0.2,
                                     double timeoutSeconds = 60, double deadlineSeconds = 180)
        {
            return Create("llm", baseUrl, model, apiKey, temperature, timeoutSeconds, deadlineSeconds);
        }

        private static Translator Create(string kind, string baseUrl, string model, string apiKey, double temperature = 0.2,
                                         double timeoutSeconds = 60, double deadlineSeconds = 180)
        {
            Library.EnsureCompatible();
            using (var scope = new NativeScope())
            {
                var o = new Native.TranslatorOptions();
                Native.Check(Native.meo_translator_options_init(ref o, Native.TranslatorOptionsVersion));
                o.kind = scope.String(kind);
                o.llm_base_url = scope.String(baseUrl);
                o.llm_model = scope.String(model);
                o.llm_api_key = scope.String(apiKey);
                o.llm_temperature = temperature;
                o.llm_timeout_seconds = timeoutSeconds;
                o.llm_deadline_seconds = deadlineSeconds;
                TranslatorHandle h;
                Native.Check(Native.meo_translator_create(out h, ref o));
                return new Translator(h);
            }
        }

        public void Dispose() { Handle.Dispose(); }
        public bool IsDisposed { get { return Handle.IsClosed; } }
    }

    /// <summary>A diffusion infill model pair (root + body), loaded once and shared.</summary>
    public sealed class Model : IDisposable
    {
        internal readonly ModelHandle Handle;

        private Model(ModelHandle h) { Handle = h; }

        internal ModelHandle Live()
        {
            if (Handle.IsClosed || Handle.IsInvalid) throw new ObjectDisposedException("Meo.Model");
            return Handle;
        }

        /// <summary>Loads root.pt/.json and body.pt/.json from `dir` (null: $MEO_MODEL_DIR, the
        /// installation's share/meo/models, the source tree's models/).</summary>
        public static Model Load(string dir = null)
        {
            Library.EnsureCompatible();
            ModelHandle h;
            Native.Check(Native.meo_model_load(out h, Native.Utf8(dir)));
            return new Model(h);
        }

        /// <summary>JSON: folder, fps, frames, training steps, feature width.</summary>
        public string InfoJson()
        {
            IntPtr text;
            Native.Check(Native.meo_model_info_json(out text, Live()));
            return Native.TakeString(text);
        }

        public void Dispose() { Handle.Dispose(); }
        public bool IsDisposed { get { return Handle.IsClosed; } }
    }
}
