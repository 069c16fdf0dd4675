// esbuild's text loader gives a CSS file's text.
declare module "*.css" {
  const text: string;
  export default text;
}
