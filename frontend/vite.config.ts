import { defineConfig } from "vitest/config";

// Relative asset paths: the backend serves the built console from its own root, offline.
export default defineConfig({
  base: "./",
  build: { outDir: "dist", emptyOutDir: true, chunkSizeWarningLimit: 600 },
  test: { include: ["test/**/*.test.ts"], environment: "node" },
});
